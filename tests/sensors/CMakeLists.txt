sfc_add_present_subdirectories(range sim replay usb demo)
