# AddFmu.cmake: aerocosim_add_fmu() builds a unit as <Id>.so + mdgen_<Id> + <Id>.fmu, with its XML/packaging tests.
#
# aerocosim_add_fmu(NAME <Id> SOURCES <adapter .c ...> LIBRARIES <core libs ...> [RESOURCES <files/dirs ...>]
#                   [XML <path>])
#   target fmuso_<Id>   : <Id>.so (hidden visibility, version script exporting fmi2* only, -Wl,--no-undefined,
#                         DT_RPATH $ORIGIN) linked with the unit's libraries and acs_fmi_common
#   target mdgen_<Id>   : prints modelDescription.xml from the unit's variable table
#   target fmu_<Id>     : ${AEROCOSIM_FMU_DIR}/<Id>.fmu (in ALL)
#   target update_md_<Id>: rewrites modelDescriptions/<Id>.xml from the generator (commit the result)
#   tests md.<Id>.uptodate (packaged XML == a fresh generation, byte for byte), md.<Id>.xsd (xmllint with the
#         FMI 2.0 schema), fmu.<Id>.selfcontained (every NEEDED of every .so resolves inside binaries/linux64 or
#         to a core system library, also as `env -i ldd` sees it; DT_RPATH is $ORIGIN-based; the .so exports
#         exactly the 34 fmi2 functions; unless BUNDLED_LIBS: no library is bundled, every NEEDED is a core system
#         library and every undefined dynamic symbol is versioned for glibc (GLIBC_*), so nothing a host has
#         loaded can be interposed), fmu.<Id>.glibc (the GLIBC_x.y versions every binary in binaries/linux64
#         needs, from .gnu.version_r: the newest must be <= AEROCOSIM_GLIBC_MAX, 2.34 = RHEL 9; the test
#         prints the oldest glibc the FMU loads on), check.<Id> (`aerocosim check`, when the master's CLI
#         target exists: the whole DefaultExperiment with default start values).
# BUNDLED_LIBS is for the fixture that tests the bundling of shared libraries (AcsDeps): the aerocosim units
# link their dependencies statically (cmake/Dependencies.cmake) and must pass the isolation check.
# NO_CHECK_TEST leaves out check.<Id> (a fixture built to fail `aerocosim check`, tested on its own).
# The packaged XML is XML <path> when given (test units generate it into the build dir), otherwise the committed
# modelDescriptions/<Id>.xml; while that file does not exist yet the generated one is packaged and
# md.<Id>.uptodate fails, saying to run update_md_<Id>.
#
# Shared libraries (only the BUNDLED_LIBS fixture has any): every non-system library the .so needs
# (transitively) is copied beside it. Core system
# libraries are NOT copied: glibc's (libc, libm, libdl, libpthread, librt, libutil, libresolv, libmvec, ld-linux),
# libgcc_s and libstdc++ (any Linux host that runs an FMI tool has them, and a second libstdc++ in the tool's
# process is worse than using the host's), and the sanitizer runtimes (present wherever a sanitizer build
# runs). No patchelf is needed: the .so carries DT_RPATH (not RUNPATH) = $ORIGIN, and glibc searches the
# DT_RPATH of the loading chain for the dependencies of copied libraries too. The rpath is spelled
# "$ORIGIN/../linux64" (the same directory, binaries/linux64) rather than "$ORIGIN": glibc's ld.so scans the
# strdup'ed rpath with a 16-byte strncmp, which valgrind reports as an invalid read past an 8-byte "$ORIGIN"
# block; the longer string keeps every FMU with bundled libraries clean under valgrind.
#
# The same file doubles as the build/test-time script (cmake -DACS_MODE=pack|uptodate|xsd|selfcontained -P).

set(ACS_FMU_CORE_LIB_REGEX
    "^(libc|libm|libdl|libpthread|librt|libutil|libresolv|libmvec|libgcc_s|libstdc\\+\\+|ld-linux-x86-64|ld-linux|linux-vdso|libasan|libubsan|liblsan|libtsan)\\.so")

if(CMAKE_SCRIPT_MODE_FILE AND DEFINED ACS_MODE)
  if(ACS_MODE STREQUAL "pack")
    include(${ACS_CONFIG})
    set(xml ${ACS_XML})
    if(NOT EXISTS ${xml})
      set(xml ${ACS_XML_GENERATED})
    endif()
    file(REMOVE_RECURSE ${ACS_STAGE})
    set(bin ${ACS_STAGE}/binaries/linux64)
    file(MAKE_DIRECTORY ${bin} ${ACS_STAGE}/resources)
    file(COPY_FILE ${ACS_SO} ${bin}/${ACS_ID}.so)
    file(GET_RUNTIME_DEPENDENCIES LIBRARIES ${ACS_SO}
         RESOLVED_DEPENDENCIES_VAR deps UNRESOLVED_DEPENDENCIES_VAR unresolved
         PRE_EXCLUDE_REGEXES "${ACS_FMU_CORE_LIB_REGEX}"
         POST_EXCLUDE_REGEXES "/${ACS_FMU_CORE_LIB_REGEX}")
    if(unresolved)
      message(FATAL_ERROR "${ACS_ID}.fmu: unresolved shared libraries of ${ACS_SO}: ${unresolved}")
    endif()
    foreach(d IN LISTS deps)
      get_filename_component(base ${d} NAME)
      if(base MATCHES "${ACS_FMU_CORE_LIB_REGEX}")
        continue()
      endif()
      file(REAL_PATH ${d} real)
      file(COPY_FILE ${real} ${bin}/${base})
    endforeach()
    file(COPY_FILE ${xml} ${ACS_STAGE}/modelDescription.xml)
    foreach(r IN LISTS ACS_RESOURCES)
      file(COPY ${r} DESTINATION ${ACS_STAGE}/resources)
    endforeach()
    if(NOT EXISTS ${ACS_STAGE}/resources/README.txt)
      file(WRITE ${ACS_STAGE}/resources/README.txt
           "Resources of the aerocosim FMU ${ACS_ID} (default data read at instantiation, if any).\n")
    endif()
    get_filename_component(fmu_dir ${ACS_FMU} DIRECTORY)
    file(MAKE_DIRECTORY ${fmu_dir})
    file(REMOVE ${ACS_FMU}.tmp)
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar cf ${ACS_FMU}.tmp --format=zip
                            modelDescription.xml binaries resources
                    WORKING_DIRECTORY ${ACS_STAGE} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${ACS_ID}.fmu: zip failed (${rc})")
    endif()
    file(RENAME ${ACS_FMU}.tmp ${ACS_FMU})
  elseif(ACS_MODE STREQUAL "uptodate")
    # a fresh generation must equal the packaged XML byte for byte (also proves generation is deterministic)
    if(NOT EXISTS ${ACS_XML})
      message(FATAL_ERROR "${ACS_XML} does not exist: run `cmake --build <build> --target update_md_${ACS_ID}` "
                          "and commit it")
    endif()
    execute_process(COMMAND ${ACS_MDGEN} -o ${ACS_TMP} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "mdgen_${ACS_ID} failed (${rc})")
    endif()
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${ACS_XML} ${ACS_TMP} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${ACS_XML} differs from a fresh generation (${ACS_TMP}): run "
                          "`cmake --build <build> --target update_md_${ACS_ID}` and commit it")
    endif()
    message(STATUS "${ACS_XML} is up to date")
  elseif(ACS_MODE STREQUAL "xsd")
    set(xml ${ACS_XML})
    if(NOT EXISTS ${xml})
      set(xml ${ACS_XML_GENERATED})
    endif()
    execute_process(COMMAND ${ACS_XMLLINT} --noout --schema ${ACS_SCHEMA} ${xml} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${xml} is not valid against ${ACS_SCHEMA}")
    endif()
  elseif(ACS_MODE STREQUAL "selfcontained")
    file(REMOVE_RECURSE ${ACS_TMP})
    file(MAKE_DIRECTORY ${ACS_TMP})
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar xf ${ACS_FMU} WORKING_DIRECTORY ${ACS_TMP} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "cannot unzip ${ACS_FMU}")
    endif()
    set(bin ${ACS_TMP}/binaries/linux64)
    foreach(f modelDescription.xml binaries/linux64/${ACS_ID}.so resources)
      if(NOT EXISTS ${ACS_TMP}/${f})
        message(FATAL_ERROR "${ACS_FMU}: ${f} missing")
      endif()
    endforeach()
    file(GLOB sos ${bin}/*.so*)
    set(bad "")
    foreach(so IN LISTS sos)
      execute_process(COMMAND ${ACS_READELF} -d ${so} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "readelf -d ${so} failed")
      endif()
      string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*\\[[^]\n]*\\]" needed "${out}")
      foreach(n IN LISTS needed)
        string(REGEX REPLACE ".*\\[(.*)\\]" "\\1" lib "${n}")
        if(NOT EXISTS ${bin}/${lib} AND NOT lib MATCHES "${ACS_FMU_CORE_LIB_REGEX}")
          list(APPEND bad "${so} needs ${lib}: neither in binaries/linux64 nor a core system library")
        endif()
      endforeach()
    endforeach()
    # the dynamic loader's view, with an empty environment: every resolved library inside the FMU or core
    execute_process(COMMAND env -i ${ACS_LDD} ${bin}/${ACS_ID}.so OUTPUT_VARIABLE out RESULT_VARIABLE rc)
    string(REPLACE "\n" ";" lines "${out}")
    foreach(l IN LISTS lines)
      if(l MATCHES "not found")
        list(APPEND bad "ldd: ${l}")
      elseif(l MATCHES "^[ \t]*([^ \t]+) => ([^ \t]+)")
        set(lib ${CMAKE_MATCH_1})
        set(path ${CMAKE_MATCH_2})
        get_filename_component(pdir ${path} DIRECTORY)
        file(REAL_PATH ${bin} rbin)
        file(REAL_PATH ${pdir} rpdir)
        if(NOT rpdir STREQUAL rbin AND NOT lib MATCHES "${ACS_FMU_CORE_LIB_REGEX}")
          list(APPEND bad "ldd: ${lib} resolves outside the FMU to ${path}")
        endif()
      endif()
    endforeach()
    execute_process(COMMAND ${ACS_READELF} -d ${bin}/${ACS_ID}.so OUTPUT_VARIABLE out)
    if(NOT out MATCHES "\\(RPATH\\)[^\n]*\\[\\$ORIGIN")
      list(APPEND bad "${ACS_ID}.so has no DT_RPATH $ORIGIN")
    endif()
    # exports: exactly the FMI 2.0 CS functions are defined global symbols of <Id>.so
    execute_process(COMMAND ${ACS_READELF} --dyn-syms -W ${bin}/${ACS_ID}.so OUTPUT_VARIABLE out)
    string(REPLACE "\n" ";" lines "${out}")
    set(exported "")
    foreach(l IN LISTS lines)
      if(l MATCHES "^ *[0-9]+: [0-9a-f]+ +[0-9]+ +(FUNC|OBJECT) +(GLOBAL|WEAK) +DEFAULT +[0-9]+ +([^ @]+)")
        list(APPEND exported ${CMAKE_MATCH_3})
      endif()
    endforeach()
    list(LENGTH exported n_exported)
    foreach(sym IN LISTS exported)
      if(NOT sym MATCHES "^fmi2")
        list(APPEND bad "${ACS_ID}.so exports ${sym} (only fmi2* may be visible)")
      endif()
    endforeach()
    if(NOT n_exported EQUAL 34)
      list(APPEND bad "${ACS_ID}.so exports ${n_exported} symbols, FMI 2.0 CS has 34 functions: ${exported}")
    endif()
    if(ACS_ISOLATED)
      # isolation: nothing bundled, and the loader can bind nothing of the unit outside glibc. The weak
      # crt hooks (__gmon_start__, the _ITM_ transactional-memory pair) are unversioned in every shared
      # object and harmless when a host defines them. In the sanitizer build the symbol check is left out:
      # the ASan runtime (NEEDED first) intercepts libc by design, so memcpy, calloc, ... and its own
      # __asan_* are bound unversioned there; the normal build carries the check.
      foreach(so IN LISTS sos)
        get_filename_component(base ${so} NAME)
        if(NOT base STREQUAL "${ACS_ID}.so")
          list(APPEND bad "${base} is bundled: a host that loaded its own copy first could be bound instead")
        endif()
      endforeach()
      foreach(l IN LISTS lines)
        if(l MATCHES "^ *[0-9]+: [0-9a-f]+ +[0-9]+ +[A-Z_]+ +(GLOBAL|WEAK) +DEFAULT +UND +([^ ]+)")
          set(bind ${CMAKE_MATCH_1})
          set(sym ${CMAKE_MATCH_2})
          if(sym MATCHES "@GLIBC_[0-9.]+( \\([0-9]+\\))?$")
            continue()
          endif()
          if(bind STREQUAL "WEAK" AND sym MATCHES "^(__gmon_start__|_ITM_deregisterTMCloneTable|_ITM_registerTMCloneTable)$")
            continue()
          endif()
          if(ACS_SANITIZE)
            continue()
          endif()
          list(APPEND bad "${ACS_ID}.so leaves ${sym} to the dynamic loader (not a versioned glibc symbol): a host's "
                          "copy would be bound. Link its library statically (cmake/Dependencies.cmake)")
        endif()
      endforeach()
    endif()
    file(REMOVE_RECURSE ${ACS_TMP})
    if(bad)
      string(REPLACE ";" "\n  " bad "${bad}")
      message(FATAL_ERROR "${ACS_FMU} is not self-contained:\n  ${bad}")
    endif()
    message(STATUS "${ACS_FMU}: self-contained (${sos})")
  elseif(ACS_MODE STREQUAL "glibc")
    # the glibc symbol versions each binary needs (.gnu.version_r of readelf -V): the newest is the oldest
    # glibc the FMU loads on
    file(REMOVE_RECURSE ${ACS_TMP})
    file(MAKE_DIRECTORY ${ACS_TMP})
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar xf ${ACS_FMU} WORKING_DIRECTORY ${ACS_TMP} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "cannot unzip ${ACS_FMU}")
    endif()
    file(GLOB sos ${ACS_TMP}/binaries/linux64/*.so*)
    set(newest "2.0")
    set(report "")
    set(bad "")
    foreach(so IN LISTS sos)
      get_filename_component(base ${so} NAME)
      execute_process(COMMAND ${ACS_READELF} -V -W ${so} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "readelf -V ${so} failed")
      endif()
      string(FIND "${out}" ".gnu.version_r" at)
      set(so_newest "none")
      if(at GREATER -1)
        string(SUBSTRING "${out}" ${at} -1 needs)
        string(REGEX MATCHALL "Name: GLIBC_[0-9]+\\.[0-9]+(\\.[0-9]+)?" vers "${needs}")
        foreach(v IN LISTS vers)
          string(REGEX REPLACE "Name: GLIBC_" "" v "${v}")
          if(so_newest STREQUAL "none" OR v VERSION_GREATER so_newest)
            set(so_newest ${v})
          endif()
        endforeach()
        # the symbols that need the newest version, to name the offender
        if(NOT so_newest STREQUAL "none" AND so_newest VERSION_GREATER ACS_GLIBC_MAX)
          execute_process(COMMAND ${ACS_READELF} --dyn-syms -W ${so} OUTPUT_VARIABLE syms)
          string(REGEX MATCHALL "[^ \n]+@GLIBC_[0-9.]+" used "${syms}")
          set(offenders "")
          foreach(u IN LISTS used)
            string(REGEX REPLACE ".*@GLIBC_" "" uv "${u}")
            if(uv VERSION_GREATER ACS_GLIBC_MAX)
              list(APPEND offenders ${u})
            endif()
          endforeach()
          string(REPLACE ";" " " offenders "${offenders}")
          list(APPEND bad "${base} needs GLIBC_${so_newest} (${offenders}): it does not load on glibc ${ACS_GLIBC_MAX}")
        endif()
      endif()
      if(NOT so_newest STREQUAL "none" AND so_newest VERSION_GREATER newest)
        set(newest ${so_newest})
      endif()
      list(APPEND report "${base}: GLIBC_${so_newest}")
    endforeach()
    file(REMOVE_RECURSE ${ACS_TMP})
    string(REPLACE ";" ", " report "${report}")
    if(bad)
      string(REPLACE ";" "\n  " bad "${bad}")
      message(FATAL_ERROR "${ACS_FMU}: newest glibc symbol version needed ${newest} (${report}):\n  ${bad}")
    endif()
    message(STATUS "${ACS_FMU}: loads on glibc ${newest} or newer (newest symbol version needed, by binary: ${report}; "
                   "required <= ${ACS_GLIBC_MAX})")
  else()
    message(FATAL_ERROR "AddFmu.cmake: unknown ACS_MODE '${ACS_MODE}'")
  endif()
  return()
endif()

set(ACS_ADD_FMU_SCRIPT ${CMAKE_CURRENT_LIST_FILE})
# The oldest glibc every FMU must load on: 2.34 is RHEL 9's (and Rocky/Alma 9's), which many industrial sites run.
set(AEROCOSIM_GLIBC_MAX "2.34" CACHE STRING "newest GLIBC_x.y symbol version an FMU binary may need")
find_program(ACS_READELF_EXECUTABLE readelf)
find_program(ACS_LDD_EXECUTABLE ldd)

# Deferred to the end of the top-level directory, so the master's CLI target exists whatever the order.
function(_acs_fmu_add_check id fmu)
  if(TARGET aerocosim)
    add_test(NAME check.${id} COMMAND $<TARGET_FILE:aerocosim> check ${fmu})
  endif()
endfunction()

function(aerocosim_add_fmu)
  cmake_parse_arguments(F "BUNDLED_LIBS;NO_CHECK_TEST" "NAME;XML" "SOURCES;LIBRARIES;RESOURCES" ${ARGN})
  if(NOT F_NAME OR NOT F_SOURCES)
    message(FATAL_ERROR "aerocosim_add_fmu: NAME and SOURCES are required")
  endif()
  set(id ${F_NAME})
  set(work ${CMAKE_BINARY_DIR}/fmu_build/${id})
  set(stage ${CMAKE_BINARY_DIR}/fmu_stage/${id})
  set(fmu ${AEROCOSIM_FMU_DIR}/${id}.fmu)
  set(committed ${CMAKE_SOURCE_DIR}/modelDescriptions/${id}.xml)
  if(F_XML)
    set(generated ${F_XML})
    set(packaged ${F_XML})
  else()
    set(generated ${work}/modelDescription.generated.xml)
    set(packaged ${committed})
  endif()

  # the unit as a shared library: only fmi2* visible, nothing undefined, dependencies found beside it
  set(vs ${work}/exports.map)
  # file(CONFIGURE) rewrites only on change, so a re-configure does not relink or re-pack
  file(CONFIGURE OUTPUT ${vs} CONTENT "{ global: fmi2*; local: *; };\n" @ONLY)
  add_library(fmuso_${id} SHARED ${F_SOURCES})
  target_link_libraries(fmuso_${id} PRIVATE ${F_LIBRARIES} acs_fmi_common)
  set_target_properties(fmuso_${id} PROPERTIES OUTPUT_NAME ${id} PREFIX "" SUFFIX ".so"
                        LIBRARY_OUTPUT_DIRECTORY ${work}
                        C_VISIBILITY_PRESET hidden
                        BUILD_RPATH "\$ORIGIN/../linux64" LINK_DEPENDS ${vs})
  # acs_fmi_common is an archive: -u pulls every fmi2 entry point in although the adapter references none
  set(fns fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
      fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
      fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
      fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
      fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives
      fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus
      fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus)
  set(undef "")
  foreach(fn IN LISTS fns)
    list(APPEND undef "LINKER:-u,${fn}")
  endforeach()
  # -z text: a non-PIC object from a static archive is a link error, never a text relocation
  target_link_options(fmuso_${id} PRIVATE ${undef} "LINKER:--no-undefined" "LINKER:--version-script=${vs}"
                      "LINKER:--disable-new-dtags" "LINKER:-z,text")

  # the generator: same adapter and libraries, plus the mdgen main
  add_executable(mdgen_${id} ${F_SOURCES} ${ACS_FMI_MDGEN_MAIN})
  target_link_libraries(mdgen_${id} PRIVATE ${F_LIBRARIES} acs_fmi_common)
  add_custom_command(OUTPUT ${generated}
                     COMMAND mdgen_${id} -o ${generated}
                     DEPENDS mdgen_${id}
                     COMMENT "Generating modelDescription.xml of ${id}" VERBATIM)
  add_custom_target(update_md_${id}
                    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_SOURCE_DIR}/modelDescriptions
                    COMMAND mdgen_${id} -o ${committed}
                    DEPENDS mdgen_${id} COMMENT "Writing ${committed}" VERBATIM)

  # packaging
  set(resources "")
  foreach(r IN LISTS F_RESOURCES)
    get_filename_component(ra ${r} ABSOLUTE)
    list(APPEND resources ${ra})
  endforeach()
  set(cfg ${work}/pack_config.cmake)
  set(cfg_text "set(ACS_ID \"${id}\")\nset(ACS_SO \"${work}/${id}.so\")\nset(ACS_XML \"${packaged}\")\n"
               "set(ACS_XML_GENERATED \"${generated}\")\nset(ACS_STAGE \"${stage}\")\n"
               "set(ACS_FMU \"${fmu}\")\nset(ACS_RESOURCES \"${resources}\")\n")
  string(CONCAT cfg_text ${cfg_text})
  file(CONFIGURE OUTPUT ${cfg} CONTENT "${cfg_text}" @ONLY)
  set(deps fmuso_${id} ${generated} ${resources} ${ACS_ADD_FMU_SCRIPT} ${cfg})
  if(NOT F_XML AND EXISTS ${committed})
    list(APPEND deps ${committed})
  endif()
  add_custom_command(OUTPUT ${fmu}
                     COMMAND ${CMAKE_COMMAND} -DACS_MODE=pack -DACS_CONFIG=${cfg} -P ${ACS_ADD_FMU_SCRIPT}
                     DEPENDS ${deps} COMMENT "Packaging ${fmu}" VERBATIM)
  add_custom_target(fmu_${id} ALL DEPENDS ${fmu})
  set_property(GLOBAL APPEND PROPERTY ACS_FMUS ${id})

  # tests
  add_test(NAME md.${id}.uptodate
           COMMAND ${CMAKE_COMMAND} -DACS_MODE=uptodate -DACS_ID=${id} -DACS_XML=${packaged}
                   -DACS_MDGEN=$<TARGET_FILE:mdgen_${id}> -DACS_TMP=${work}/uptodate_check.xml
                   -P ${ACS_ADD_FMU_SCRIPT})
  add_test(NAME md.${id}.xsd
           COMMAND ${CMAKE_COMMAND} -DACS_MODE=xsd -DACS_XML=${packaged} -DACS_XML_GENERATED=${generated}
                   -DACS_XMLLINT=${XMLLINT_EXECUTABLE} -DACS_SCHEMA=${AEROCOSIM_SCHEMA_DIR}/fmi2ModelDescription.xsd
                   -P ${ACS_ADD_FMU_SCRIPT})
  add_test(NAME fmu.${id}.selfcontained
           COMMAND ${CMAKE_COMMAND} -DACS_MODE=selfcontained -DACS_ID=${id} -DACS_FMU=${fmu}
                   -DACS_TMP=${work}/selfcontained_check -DACS_READELF=${ACS_READELF_EXECUTABLE}
                   -DACS_LDD=${ACS_LDD_EXECUTABLE} -DACS_ISOLATED=$<NOT:$<BOOL:${F_BUNDLED_LIBS}>>
                   -DACS_SANITIZE=$<BOOL:${AEROCOSIM_SANITIZE}> -P ${ACS_ADD_FMU_SCRIPT})
  add_test(NAME fmu.${id}.glibc
           COMMAND ${CMAKE_COMMAND} -DACS_MODE=glibc -DACS_FMU=${fmu} -DACS_TMP=${work}/glibc_check
                   -DACS_READELF=${ACS_READELF_EXECUTABLE} -DACS_GLIBC_MAX=${AEROCOSIM_GLIBC_MAX}
                   -P ${ACS_ADD_FMU_SCRIPT})
  if(NOT F_NO_CHECK_TEST)
    cmake_language(EVAL CODE "cmake_language(DEFER DIRECTORY \"${CMAKE_SOURCE_DIR}\" CALL _acs_fmu_add_check \"${id}\" \"${fmu}\")")
  endif()
endfunction()
