sfc_add_plugin(ticker SOURCES ticker.cpp)
