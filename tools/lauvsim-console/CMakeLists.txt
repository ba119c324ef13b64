# lauvsim-console: the shore operator's console (docs/shore.md).
#   lauv::console_view  what the console knows and says: the view model, its
#                       text and an abort's status, no DDS entities and no
#                       terminal (tested on their own)
#   lauv::console       its DDS side: the subscriber that finds the vehicles,
#                       and the abort
#   lauvsim-console     the program: the ncurses screen, --lines, --abort
find_package(spdlog REQUIRED)
add_library(lauv_console_view STATIC vehicle_view.cpp view_text.cpp abort_status.cpp)
add_library(lauv::console_view ALIAS lauv_console_view)
target_include_directories(lauv_console_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lauv_console_view PUBLIC lauv::idl PRIVATE fmt::fmt lauv::build_flags)

add_library(lauv_console STATIC shore_subscriber.cpp abort_sender.cpp)
add_library(lauv::console ALIAS lauv_console)
target_link_libraries(lauv_console PUBLIC lauv::console_view lauv::topics PRIVATE spdlog::spdlog
  lauv::build_flags)

find_package(Curses REQUIRED)
add_executable(lauvsim-console main.cpp terminal_screen.cpp)
target_include_directories(lauvsim-console PRIVATE ${CURSES_INCLUDE_DIRS})
target_link_libraries(lauvsim-console PRIVATE lauv::console spdlog::spdlog ${CURSES_LIBRARIES}
  lauv::cli lauv::build_flags)
install(TARGETS lauvsim-console RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT lauvsim-shore)
