# Install.TemplatePlugin: what sdk/template/README.md tells an author to do, against the
# installed ejecta: copy the template, build it out of tree, list it, check it, run it, install it.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")
set(src "${WORK_DIR}/eos-murnaghan")
file(REMOVE_RECURSE "${src}" "${WORK_DIR}/water-world")
file(COPY "${PREFIX}/share/ejecta/template/" DESTINATION "${src}")
configure_and_build("template" "${src}" "${src}/build")
if(NOT EXISTS "${src}/build/libejecta-eos-murnaghan.so.manifest.json")
  message(FATAL_ERROR "the build wrote no component manifest for libejecta-eos-murnaghan.so")
endif()

# On the plugin path, `ejecta plugins` lists the template's EOS (and `describe` its parameters).
run("ejecta plugins" COMMAND "${EJECTA}" plugins ENV "EJECTA_PLUGIN_PATH=${src}/build" OUTPUT out)
expect_in("ejecta plugins" "${out}" "${src}/build/libejecta-eos-murnaghan.so" "plugin eos-murnaghan 1.0.0"
          "eos.murnaghan")
expect_not_in("ejecta plugins" "${out}" "refused")
run("ejecta describe" COMMAND "${EJECTA}" describe eos murnaghan ENV "EJECTA_PLUGIN_PATH=${src}/build" OUTPUT out)
expect_in("ejecta describe" "${out}" "bulk_modulus" "min_pressure" "water")

# Its conformance data (plugin_paths: [build] finds the library), through the installed tester.
run("eos-conformance" COMMAND "${EJECTA}" eos-conformance conformance.yaml WORKING_DIRECTORY "${src}" OUTPUT out)
expect_in("eos-conformance" "${out}" "PASS zero_pressure_at_reference" "PASS positive_sound_speed_squared"
          "PASS continuity_at_regime_switches")
expect_not_in("eos-conformance" "${out}" "FAIL")

# One state through `ejecta eos`: P(1100 kg/m^3) = 304.7 MPa (1.1^7.15 - 1).
run("ejecta eos" COMMAND "${EJECTA}" eos murnaghan --preset water --rho 1100 --u 0 --json
    ENV "EJECTA_PLUGIN_PATH=${src}/build" OUTPUT out)
expect_in("ejecta eos" "${out}" "\"pressure\": 297623978.96961" "\"regime\": \"compressed\"")

# Its scenario, to the end.
run("the template's scenario" COMMAND "${EJECTA}" run scenario.yaml --out "${WORK_DIR}/water-world" --quiet
    WORKING_DIRECTORY "${src}" OUTPUT out)
foreach(_f resolved.yaml manifest.json diagnostics.csv analysis/bound-mass.json snapshot_0000.h5)
  if(NOT EXISTS "${WORK_DIR}/water-world/${_f}")
    message(FATAL_ERROR "the template's scenario wrote no ${_f}:\n${out}")
  endif()
endforeach()
file(READ "${WORK_DIR}/water-world/manifest.json" manifest)
expect_in("run manifest" "${manifest}" "\"status\": \"finished\"" "libejecta-eos-murnaghan.so" "\"murnaghan\""
          "eos.murnaghan (material water): cold (P independent of u); no tension")
file(READ "${WORK_DIR}/water-world/analysis/bound-mass.json" bound)
expect_in("bound mass" "${bound}" "bound_fraction")

# Installed beside ejecta's own plugins, it is found without EJECTA_PLUGIN_PATH.
run("install the template" COMMAND ${CMAKE_COMMAND} --install "${src}/build" --prefix "${PREFIX}")
# Installed, it still finds libejecta_core by itself (RUNPATH), for tools that open it directly.
file(READ_ELF "${PREFIX}/lib/ejecta/plugins/libejecta-eos-murnaghan.so" RUNPATH runpath)
expect_in("installed RUNPATH" "${runpath}" "$ORIGIN/../.." "${PREFIX}/lib")
run("ejecta plugins after install" COMMAND "${EJECTA}" plugins ENV EJECTA_PLUGIN_PATH= OUTPUT out)
expect_in("ejecta plugins after install" "${out}" "${PREFIX}/lib/ejecta/plugins/libejecta-eos-murnaghan.so"
          "eos.murnaghan")
file(REMOVE "${PREFIX}/lib/ejecta/plugins/libejecta-eos-murnaghan.so"
            "${PREFIX}/lib/ejecta/plugins/libejecta-eos-murnaghan.so.manifest.json")
