sfc_add_present_subdirectories(core superquadric geometry sim vehicle threat comms)
