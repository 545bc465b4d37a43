add_executable(crosscheck
    bench_command.cpp
    check_command.cpp
    compare_command.cpp
    conformance_command.cpp
    coverage_command.cpp
    export_command.cpp
    main.cpp
    print_compare.cpp
    refs_command.cpp
    report_command.cpp
    render_command.cpp
    tabulate_command.cpp
    twin_bounds_command.cpp
)
target_link_libraries(crosscheck PRIVATE crosscheck_harness CLI11::CLI11)
