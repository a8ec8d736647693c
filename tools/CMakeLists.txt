add_subdirectory(pogo)
