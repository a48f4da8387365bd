add_subdirectory(mu)
