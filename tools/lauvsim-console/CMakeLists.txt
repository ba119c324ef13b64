# lauvsim-console: the shore operator's console (docs/shore.md). The view
# model and its text are a library of their own, tested without a terminal.
find_package(spdlog REQUIRED)
add_library(lauv_console STATIC vehicle_view.cpp view_text.cpp shore_subscriber.cpp
  abort_sender.cpp)
add_library(lauv::console ALIAS lauv_console)
target_include_directories(lauv_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lauv_console PUBLIC lauv::dds spdlog::spdlog PRIVATE lauv::build_flags)

find_package(Curses REQUIRED)
add_executable(lauvsim-console main.cpp terminal_screen.cpp)
target_include_directories(lauvsim-console PRIVATE ${CURSES_INCLUDE_DIRS})
target_link_libraries(lauvsim-console PRIVATE lauv::console ${CURSES_LIBRARIES} CLI11::CLI11
  lauv::build_flags)
install(TARGETS lauvsim-console RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
