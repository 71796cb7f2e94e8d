# Examples of extending saycan: a skill plugin with a manifest that composes skills, and a
# client of the DDS service in plain C.
add_subdirectory(plugins/wipe_table)
add_subdirectory(client)
