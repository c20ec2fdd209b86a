sfc_add_present_subdirectories(core plugins fusion sensors comms tools bench)
