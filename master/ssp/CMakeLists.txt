# SSP 1.0 export and import of a case's coupled system (part of the coupled master's library: the coupled
# commands read an .ssp in place of a case folder).
target_sources(acs_coupled PRIVATE mst_ssp_write.c mst_ssp_read.c mst_cmd_ssp.c)
target_include_directories(acs_coupled PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
