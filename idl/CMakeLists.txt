# saycan_idl: the DDS wire types, compiled by Cyclone DDS's idlc into C types and topic
# descriptors: saycan.idl, the service's keyed types, included as "idl/saycan.h", and
# ros2/saycan_msgs.idl, the keyless ones of its ROS 2 topics, as "idl/saycan_msgs.h".
idlc_generate(TARGET saycan_idl_generated FILES saycan.idl DEFAULT_EXTENSIBILITY final)
idlc_generate(TARGET saycan_msgs_idl_generated FILES ros2/saycan_msgs.idl DEFAULT_EXTENSIBILITY final)
add_library(saycan_idl STATIC)
target_link_libraries(saycan_idl PRIVATE saycan_idl_generated saycan_msgs_idl_generated PUBLIC CycloneDDS::ddsc)
target_include_directories(saycan_idl PUBLIC ${PROJECT_BINARY_DIR})
