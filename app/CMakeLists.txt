add_executable(crosscheck
    main.cpp
    render_command.cpp
)
target_link_libraries(crosscheck PRIVATE crosscheck_engine CLI11::CLI11)
