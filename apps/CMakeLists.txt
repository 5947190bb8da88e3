add_subdirectory(columba)
