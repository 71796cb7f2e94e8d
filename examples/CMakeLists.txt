# Examples of extending saycan: a skill plugin with a manifest that composes skills.
add_subdirectory(plugins/wipe_table)
