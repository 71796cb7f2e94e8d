# A client of the service in plain C: the generated wire types and the Cyclone DDS C API, and
# nothing of saycan's own code.
add_executable(saycan_client saycan_client.c)
set_target_properties(saycan_client PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_link_libraries(saycan_client PRIVATE saycan_idl)
