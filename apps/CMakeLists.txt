add_subdirectory(columba)
if(COLUMBA_HAVE_PYTHON)
  add_subdirectory(python)
endif()
