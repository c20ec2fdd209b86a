sfc_add_present_subdirectories(sfc fit mesh scan listen reference)
