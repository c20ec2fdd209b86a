sfc_add_present_subdirectories(sfc fit mesh scan scene listen reference)
