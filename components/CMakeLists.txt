# First-party component types, each a plugin built exactly as a third party would build one.
add_subdirectory(contour)
add_subdirectory(polyline)
add_subdirectory(polygon)
add_subdirectory(ellipse)
add_subdirectory(image)
