# The built-in XSD validation of `aerocosim check --xml` against xmllint's (an independent run of libxml2 on the
# vendored schema files): for every file of ACS_FILES, the same violations, as (line, message) pairs. With
# ACS_EXPECT_INVALID each file must have at least one; without, none (and check must then pass the XSD).
# cmake -DACS_EXE=aerocosim -DACS_XMLLINT=xmllint -DACS_XSD=fmi2ModelDescription.xsd -DACS_FILES="a.xml;b.xml"
#       [-DACS_EXPECT_INVALID=1] -P xsd_compare.cmake
foreach(f ${ACS_FILES})
  execute_process(COMMAND ${ACS_XMLLINT} --noout --schema ${ACS_XSD} ${f} ERROR_VARIABLE lint OUTPUT_QUIET
                  RESULT_VARIABLE lint_rc)
  execute_process(COMMAND ${ACS_EXE} check --xml ${f} OUTPUT_VARIABLE ours ERROR_QUIET RESULT_VARIABLE ours_rc)
  # xmllint: "<file>:<line>: element X: Schemas validity error : <message>"
  set(a "")
  string(REGEX MATCHALL "[^\n]*Schemas validity error : [^\n]*" lines "${lint}")
  foreach(l ${lines})
    string(REGEX REPLACE "^.*:([0-9]+): element [^:]*: Schemas validity error : (.*)$" "\\1|\\2" pair "${l}")
    list(APPEND a "${pair}")
  endforeach()
  # aerocosim: "<file>: line <line>: XSD: <message>"
  set(b "")
  string(REGEX MATCHALL "[^\n]*: line [0-9]+: XSD: [^\n]*" lines "${ours}")
  foreach(l ${lines})
    string(REGEX REPLACE "^.*: line ([0-9]+): XSD: (.*)$" "\\1|\\2" pair "${l}")
    list(APPEND b "${pair}")
  endforeach()
  list(LENGTH a na)
  if(NOT "${a}" STREQUAL "${b}")
    message(FATAL_ERROR "${f}: xmllint reports\n  ${a}\naerocosim check reports\n  ${b}")
  endif()
  if(ACS_EXPECT_INVALID AND (na EQUAL 0 OR ours_rc EQUAL 0 OR lint_rc EQUAL 0))
    message(FATAL_ERROR "${f}: expected XSD violations (xmllint ${lint_rc}, check ${ours_rc}, ${na} found)")
  endif()
  if(NOT ACS_EXPECT_INVALID AND NOT na EQUAL 0)
    message(FATAL_ERROR "${f}: expected to be valid against the XSD")
  endif()
  message(STATUS "${f}: ${na} violation(s), the same in both")
endforeach()
