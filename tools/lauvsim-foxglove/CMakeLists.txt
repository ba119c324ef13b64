# lauvsim-foxglove: the vehicles on a DDS domain, live in Foxglove over its
# WebSocket protocol (docs/foxglove.md).
#   lauv_foxglove  the protocol's messages, the Foxglove dialect of the
#                  streams (foxglove.* messages and their frames) and the
#                  WebSocket server (Boost.Beast), tested on their own
#   lauvsim-foxglove  the program: those, fed from DDS
find_package(spdlog REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
add_library(lauv_foxglove STATIC foxglove_protocol.cpp foxglove_messages.cpp client_queue.cpp
  websocket_server.cpp)
add_library(lauv::foxglove ALIAS lauv_foxglove)
target_include_directories(lauv_foxglove PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lauv_foxglove
  PUBLIC lauv::model lauv::idl
  PRIVATE Boost::headers Threads::Threads nlohmann_json::nlohmann_json spdlog::spdlog
  lauv::build_flags)

add_executable(lauvsim-foxglove main.cpp dds_channels.cpp)
target_link_libraries(lauvsim-foxglove PRIVATE lauv::foxglove lauv::topics lauv::cli
  spdlog::spdlog lauv::build_flags)
install(TARGETS lauvsim-foxglove RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT lauvsim-tools)
target_compile_definitions(lauvsim-foxglove PRIVATE LAUV_VERSION="${PROJECT_VERSION}")

# Boost.Asio uses std::atomic_thread_fence, which GCC's -fsanitize=thread
# warns it cannot see (-Wtsan, an error under -Werror). The server runs on
# one thread, so there is no race for a fence to order: the warning is off
# for its one file that includes Asio.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-Wno-tsan LAUV_HAVE_WNO_TSAN)
if(LAUV_HAVE_WNO_TSAN)
  set_source_files_properties(websocket_server.cpp PROPERTIES COMPILE_OPTIONS -Wno-tsan)
endif()
