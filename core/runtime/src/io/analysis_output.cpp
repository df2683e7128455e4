#include "ejecta/core/io/analysis_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/error.hpp"

namespace ejecta::io {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // keys in the order written

namespace {

// JSON has no NaN or infinity: such values are written as null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string table_file(const std::string& pass, const std::string& table, std::size_t run) {
  char index[16];
  std::snprintf(index, sizeof index, "%04zu", run);
  return pass + "." + table + "." + index + ".csv";
}

// CSV cells: round-trip precision; NaN and infinities as nan, inf, -inf (what numpy and pandas read).
std::string cell(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return core::format_real(v);
}

std::string table_csv(const sdk::AnalysisTable& t) {
  std::ostringstream out;
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    out << (c ? "," : "") << t.columns[c];
    if (c < t.dimensions.size() && !t.dimensions[c].dimensionless()) out << " [" << t.dimensions[c].si_unit() << "]";
  }
  out << '\n';
  for (const auto& row : t.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << cell(row[c]);
    out << '\n';
  }
  return out.str();
}

}  // namespace

struct AnalysisOutput::Document {
  json units = json::object();    // value name -> SI unit, in the order first seen
  json records = json::array();   // one object per run of the pass
};

AnalysisOutput::AnalysisOutput(fs::path dir, std::string pass)
    : dir_(std::move(dir)), pass_(std::move(pass)), doc_(std::make_unique<Document>()) {}

AnalysisOutput::~AnalysisOutput() = default;

namespace {

// One run's record; `files` names the table files written (empty: none written).
json make_record(const sdk::StepInfo& step, const sdk::AnalysisResult& result, const std::vector<std::string>& files) {
  json r = {{"step", step.step}, {"time", number(step.time)}};
  for (const auto& v : result.values) r[v.name] = number(v.value);
  r["warnings"] = result.warnings;
  json tables = json::object();
  for (std::size_t k = 0; k < result.tables.size(); ++k)
    tables[result.tables[k].name] = k < files.size() ? json(files[k]) : json(nullptr);
  r["tables"] = tables;
  return r;
}

}  // namespace

std::string analysis_record(const sdk::StepInfo& step, const sdk::AnalysisResult& result) {
  return make_record(step, result, {}).dump();
}

std::string AnalysisOutput::add(const sdk::StepInfo& step, const sdk::AnalysisResult& result) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw sdk::RuntimeError("cannot create the analysis folder " + dir_.string() + ": " + ec.message());
  for (const auto& v : result.values)
    if (!doc_->units.contains(v.name)) doc_->units[v.name] = v.dimension.si_unit();
  std::vector<std::string> files;
  for (const auto& t : result.tables) {
    files.push_back(table_file(pass_, t.name, doc_->records.size()));
    write_text_atomic(dir_ / files.back(), table_csv(t));
  }
  doc_->records.push_back(make_record(step, result, files));
  write();
  return doc_->records.back().dump();
}

std::string AnalysisOutput::state_json() const {
  return json{{"pass", pass_}, {"units", doc_->units}, {"records", doc_->records}}.dump();
}

void AnalysisOutput::restore(const std::string& text) {
  json doc = json::parse(text, nullptr, false);
  if (!doc.is_object() || !doc.contains("records") || !doc["records"].is_array() || !doc.contains("units") ||
      !doc["units"].is_object())
    throw sdk::InputError("the checkpoint's records of analysis pass '" + pass_ + "' are not readable JSON");
  doc_->units = std::move(doc["units"]);
  doc_->records = std::move(doc["records"]);
}

void AnalysisOutput::write() const {
  const json doc = {{"pass", pass_}, {"units", doc_->units}, {"records", doc_->records}};
  write_text_atomic(dir_ / (pass_ + ".json"), doc.dump(2) + "\n");

  std::ostringstream csv;
  csv << "step,time";
  for (const auto& [name, unit] : doc_->units.items()) csv << ',' << name;
  csv << '\n';
  for (const auto& r : doc_->records) {
    csv << r["step"].get<std::int64_t>() << ',' << (r["time"].is_number() ? cell(r["time"].get<double>()) : "nan");
    for (const auto& [name, unit] : doc_->units.items()) {
      csv << ',';
      if (r.contains(name) && r[name].is_number()) csv << cell(r[name].get<double>());
      else if (r.contains(name)) csv << "nan";
    }
    csv << '\n';
  }
  write_text_atomic(dir_ / (pass_ + ".csv"), csv.str());
}

}  // namespace ejecta::io
