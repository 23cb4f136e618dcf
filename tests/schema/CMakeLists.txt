# The vendored FMI 2.0 XSD must be the one the project was given (../shared/fmi2-schema), when present.
set(SHARED_SCHEMA ${PROJECT_SOURCE_DIR}/../shared/fmi2-schema)
if(EXISTS ${SHARED_SCHEMA}/fmi2ModelDescription.xsd)
  foreach(xsd fmi2Annotation fmi2AttributeGroups fmi2ModelDescription fmi2ScalarVariable fmi2Type fmi2Unit
              fmi2VariableDependency)
    add_test(NAME schema.vendored.${xsd}
             COMMAND ${CMAKE_COMMAND} -E compare_files ${PROJECT_SOURCE_DIR}/third_party/fmi2-schema/${xsd}.xsd
                     ${SHARED_SCHEMA}/${xsd}.xsd)
  endforeach()
endif()

# Likewise the vendored SSP 1.0 XSD (../shared/ssp-schema).
set(SHARED_SSP_SCHEMA ${PROJECT_SOURCE_DIR}/../shared/ssp-schema)
if(EXISTS ${SHARED_SSP_SCHEMA}/SystemStructureDescription.xsd)
  foreach(xsd SystemStructureCommon SystemStructureDescription SystemStructureParameterMapping
              SystemStructureParameterValues SystemStructureSignalDictionary)
    add_test(NAME schema.vendored.ssp.${xsd}
             COMMAND ${CMAKE_COMMAND} -E compare_files ${PROJECT_SOURCE_DIR}/third_party/ssp-schema/${xsd}.xsd
                     ${SHARED_SSP_SCHEMA}/${xsd}.xsd)
  endforeach()
endif()
