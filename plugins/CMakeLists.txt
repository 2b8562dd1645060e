# First-party plugins that are not component types: animation operators, exporters.
add_subdirectory(operators)
