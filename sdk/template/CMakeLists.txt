# An out-of-tree Ejecta plugin: the Murnaghan EOS. Copy this folder, rename, and build against an
# installed ejecta:
#   cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=<ejecta's install prefix>
#   cmake --build build
#   EJECTA_PLUGIN_PATH=$PWD/build ejecta plugins        # lists eos.murnaghan
# (scenario.yaml and conformance.yaml name `plugin_paths: [build]`, so they find it by themselves).
cmake_minimum_required(VERSION 3.25)
project(ejecta-eos-murnaghan VERSION 1.0.0 LANGUAGES CXX)

# ejecta::sdk, ejecta::core, ejecta::ejecta and ejecta_add_plugin(); the package refuses an
# ejecta of another 0.x minor version (the SDK may change between them).
find_package(ejecta 0.1 REQUIRED)

# The library is libejecta-eos-murnaghan.so: hidden visibility, linked against libejecta_core,
# its component manifest written after the build, installed to <prefix>/lib/ejecta/plugins.
ejecta_add_plugin(eos-murnaghan SOURCES plugin.cpp murnaghan_eos.cpp)
target_compile_options(eos-murnaghan PRIVATE -Wall -Wextra -Wpedantic)
