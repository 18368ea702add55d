# One folder per capability, in the order of the paper's pipeline.
add_subdirectory(util)
add_subdirectory(geometry)
add_subdirectory(survey)
add_subdirectory(sim)
add_subdirectory(slam)
add_subdirectory(flow)
add_subdirectory(align)
add_subdirectory(labels)
