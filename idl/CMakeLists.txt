# saycan_idl: the DDS wire types, compiled from saycan.idl by Cyclone DDS's idlc into C types
# and topic descriptors. Included as "idl/saycan.h".
idlc_generate(TARGET saycan_idl_generated FILES saycan.idl DEFAULT_EXTENSIBILITY final)
add_library(saycan_idl STATIC)
target_link_libraries(saycan_idl PRIVATE saycan_idl_generated PUBLIC CycloneDDS::ddsc)
target_include_directories(saycan_idl PUBLIC ${PROJECT_BINARY_DIR})
