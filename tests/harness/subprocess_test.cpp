// run_process, find_executable and shell_quote, driven by /bin/sh -c scripts.
#include "harness/process/subprocess.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "process_watch.h"
#include "temp_dir.h"

namespace cc {
namespace {

using Outcome = ProcessResult::Outcome;

ProcessSpec sh(const std::string& script) {
    ProcessSpec spec;
    spec.argv = {"/bin/sh", "-c", script};
    spec.timeout = std::chrono::seconds(60);
    return spec;
}

bool has_text(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

using test::process_gone;

TEST(SubprocessTest, ExitZeroCapturesStdout) {
    const ProcessResult r = run_process(sh("printf 'hello\\nworld\\n'"));
    EXPECT_EQ(r.outcome, Outcome::kExited);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_TRUE(r.ok());
    EXPECT_EQ(r.stdout_text, "hello\nworld\n");
    EXPECT_EQ(r.stderr_text, "");
    EXPECT_GE(r.seconds, 0);
}

TEST(SubprocessTest, LargeOutputIsCapturedCompletely) {
    // More than a pipe's buffer on both streams, so the parent must read while the child writes.
    const ProcessResult r = run_process(
        sh("i=0; while [ $i -lt 20000 ]; do echo line$i; echo err$i >&2; i=$((i+1)); done"));
    ASSERT_TRUE(r.ok()) << r.describe();
    EXPECT_TRUE(has_text(r.stdout_text, "line0\nline1\n"));
    EXPECT_TRUE(has_text(r.stdout_text, "line19999\n"));
    EXPECT_TRUE(has_text(r.stderr_text, "err19999\n"));
    EXPECT_EQ(std::count(r.stdout_text.begin(), r.stdout_text.end(), '\n'), 20000);
}

TEST(SubprocessTest, NonZeroExitCapturesStderrAndDescribesIt) {
    const ProcessResult r = run_process(sh("echo 'something broke' >&2; exit 3"));
    EXPECT_EQ(r.outcome, Outcome::kExited);
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.stderr_text, "something broke\n");
    const std::string d = r.describe();
    EXPECT_TRUE(has_text(d, "status 3")) << d;
    EXPECT_TRUE(has_text(d, "something broke")) << d;
}

TEST(SubprocessTest, DescribeKeepsTheTailOfLongStderr) {
    const ProcessResult r =
        run_process(sh("i=0; while [ $i -lt 2000 ]; do echo noise$i >&2; i=$((i+1)); done; "
                       "echo 'the real error' >&2; exit 1"));
    const std::string d = r.describe();
    EXPECT_TRUE(has_text(d, "the real error")) << d.substr(0, 200);
    EXPECT_LT(d.size(), r.stderr_text.size());
}

TEST(SubprocessTest, KilledBySignalIsReportedWithTheSignalName) {
    const ProcessResult r = run_process(sh("echo dying >&2; kill -SEGV $$"));
    EXPECT_EQ(r.outcome, Outcome::kSignalled);
    EXPECT_EQ(r.signal, SIGSEGV);
    EXPECT_FALSE(r.ok());
    const std::string d = r.describe();
    EXPECT_TRUE(has_text(d, "signal 11")) << d;
    EXPECT_TRUE(has_text(d, "Segmentation fault")) << d;
    EXPECT_TRUE(has_text(d, "dying")) << d;
}

TEST(SubprocessTest, TimeoutKillsTheChildAndItsChildren) {
    const test::TempDir dir;
    const auto pid_file = dir.path() / "grandchild.pid";
    // The shell starts a grandchild, records its pid, then hangs as well.
    ProcessSpec spec = sh("sleep 30 & echo $! > '" + pid_file.string() + "'; sleep 30; wait");
    spec.timeout = std::chrono::milliseconds(300);
    // Had run_process waited for the script instead of killing it, the outcome would be kExited.
    const ProcessResult r = run_process(spec);
    EXPECT_EQ(r.outcome, Outcome::kTimedOut);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(has_text(r.describe(), "timed out")) << r.describe();

    std::ifstream in(pid_file);
    pid_t grandchild = 0;
    ASSERT_TRUE(in >> grandchild) << "the script did not record its child's pid";
    ASSERT_GT(grandchild, 1);
    // The grandchild was killed with the process group; give its new parent time to reap it.
    bool gone = false;
    for (int i = 0; i < 200 && !(gone = process_gone(grandchild)); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    EXPECT_TRUE(gone) << "the child's child " << grandchild << " survived the timeout";
    if (!gone) ::kill(grandchild, SIGKILL);  // the test started it: do not leave it behind
}

TEST(SubprocessTest, MissingExecutableIsNotFound) {
    ProcessSpec spec;
    spec.argv = {"crosscheck-test-no-such-program-7f3a"};
    ProcessResult r = run_process(spec);
    EXPECT_EQ(r.outcome, Outcome::kNotFound);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(has_text(r.describe(), "not found")) << r.describe();

    spec.argv = {"/nonexistent/bin/program"};
    r = run_process(spec);
    EXPECT_EQ(r.outcome, Outcome::kNotFound);
}

TEST(SubprocessTest, EmptyArgvIsRejected) {
    EXPECT_THROW(run_process(ProcessSpec{}), std::invalid_argument);
}

TEST(SubprocessTest, EnvironmentOverrideIsVisibleToTheChild) {
    ::setenv("CROSSCHECK_TEST_OVERRIDDEN", "parent", 1);
    ::setenv("CROSSCHECK_TEST_INHERITED", "inherited", 1);
    ProcessSpec spec =
        sh("printf '%s|%s|%s|' \"$CROSSCHECK_TEST_OVERRIDDEN\" \"$CROSSCHECK_TEST_NEW\" "
           "\"$CROSSCHECK_TEST_INHERITED\"; env | grep -c '^CROSSCHECK_TEST_OVERRIDDEN='");
    spec.env = {{"CROSSCHECK_TEST_OVERRIDDEN", "child"}, {"CROSSCHECK_TEST_NEW", "a b=c"}};
    const ProcessResult r = run_process(spec);
    ::unsetenv("CROSSCHECK_TEST_OVERRIDDEN");
    ::unsetenv("CROSSCHECK_TEST_INHERITED");
    ASSERT_TRUE(r.ok()) << r.describe();
    // Overridden exactly once, added, and the rest inherited.
    EXPECT_EQ(r.stdout_text, "child|a b=c|inherited|1\n");
}

TEST(SubprocessTest, WorkingDirectoryIsHonoured) {
    const test::TempDir dir;
    ProcessSpec spec = sh("pwd -P; echo x > made-here.txt");
    spec.working_directory = dir.path();
    const ProcessResult r = run_process(spec);
    ASSERT_TRUE(r.ok()) << r.describe();
    EXPECT_EQ(r.stdout_text, std::filesystem::canonical(dir.path()).string() + "\n");
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "made-here.txt"));
}

TEST(SubprocessTest, ConfinedChildWritesOnlyInsideItsFolder) {
    const test::TempDir allowed, other;
    ProcessSpec spec =
        sh("echo in > in.txt && echo out > '" + (other.path() / "out.txt").string() + "'");
    spec.working_directory = allowed.path();
    spec.writable_only_under = allowed.path();
    const ProcessResult r = run_process(spec);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(has_text(r.stderr_text, "Read-only file system")) << r.describe();
    EXPECT_TRUE(std::filesystem::exists(allowed.path() / "in.txt")) << r.describe();
    EXPECT_FALSE(std::filesystem::exists(other.path() / "out.txt"));
    // The read-only view was the child's alone.
    std::ofstream(other.path() / "parent.txt") << "still writable";
    EXPECT_TRUE(std::filesystem::exists(other.path() / "parent.txt"));
}

TEST(SubprocessTest, ConfinedChildCanStillReadAndUseDevNull) {
    const test::TempDir allowed;
    ProcessSpec spec = sh("head -c 4 /etc/hostname > /dev/null && echo ok");
    spec.writable_only_under = allowed.path();
    const ProcessResult r = run_process(spec);
    ASSERT_TRUE(r.ok()) << r.describe();
    EXPECT_EQ(r.stdout_text, "ok\n");
}

TEST(SubprocessTest, OutputTailIsBoundedAndEveryLineIsSeen) {
    // 5000 short lines on each stream, then a line of 3000 characters on stdout.
    ProcessSpec spec =
        sh("i=0; while [ $i -lt 5000 ]; do echo line$i; echo err$i >&2; i=$((i+1)); done; "
           "head -c 3000 /dev/zero | tr '\\0' x; echo");
    spec.output_tail_bytes = 1000;
    std::vector<std::string> lines;
    spec.on_stdout_line = [&](const std::string& line) { lines.push_back(line); };
    const ProcessResult r = run_process(spec);
    ASSERT_TRUE(r.ok()) << r.describe();
    std::size_t out_bytes = 3001, err_bytes = 0;
    for (int i = 0; i < 5000; ++i) {
        out_bytes += std::to_string(i).size() + 5;  // "lineN\n"
        err_bytes += std::to_string(i).size() + 4;  // "errN\n"
    }
    EXPECT_EQ(r.stdout_text.size(), 1000u);
    EXPECT_EQ(r.stderr_text.size(), 1000u);
    EXPECT_EQ(r.stdout_dropped + 1000, out_bytes);
    EXPECT_EQ(r.stderr_dropped + 1000, err_bytes);
    EXPECT_EQ(r.stdout_text, std::string(999, 'x') + "\n");
    EXPECT_EQ(r.stderr_text.substr(r.stderr_text.size() - 8), "err4999\n");
    // Every line reaches the callback, the long one cut at the tail's length.
    ASSERT_EQ(lines.size(), 5001u);
    EXPECT_EQ(lines[0], "line0");
    EXPECT_EQ(lines[4999], "line4999");
    EXPECT_EQ(lines[5000], std::string(1000, 'x'));
    EXPECT_TRUE(has_text(r.describe(), "; stderr:\n...")) << r.describe();
}

TEST(SubprocessTest, AFloodOfOutputIsBoundedAndTheTimeoutHolds) {
    const test::TempDir allowed;
    ProcessSpec spec = sh("yes xxxxxxxxxxxxxxxx >&2");
    spec.writable_only_under = allowed.path();
    spec.output_tail_bytes = 64 * 1024;
    spec.timeout = std::chrono::seconds(1);
    const ProcessResult r = run_process(spec);
    EXPECT_EQ(r.outcome, Outcome::kTimedOut) << r.describe();
    EXPECT_LT(r.seconds, 8);
    EXPECT_EQ(r.stderr_text.size(), 64u * 1024);
    // What was read and let go: far more than was kept.
    EXPECT_GT(r.stderr_dropped, std::size_t{16} << 20);
    EXPECT_TRUE(has_text(r.stderr_text, "xxxxxxxxxxxxxxxx\nxxxxxxxxxxxxxxxx\n"));
}

// A confined command that starts a process detached with setsid, marked so that
// the test finds it from outside, waits until it has been seen, then ends as `then` says.
std::string orphan_script(const std::string& marker, const std::filesystem::path& seen,
                          const std::string& then) {
    return "setsid sh -c \"sleep 60; : \"" + test::split_shell_word(marker) + " & while [ ! -e '" +
           seen.string() + "' ]; do sleep 0.02; done; " + then;
}

TEST(SubprocessTest, EveryProcessOfAConfinedCommandEndsWithIt) {
    struct Case {
        std::string then;
        Outcome outcome;
        std::chrono::milliseconds timeout;
    };
    for (const Case& c : {Case{"exit 0", Outcome::kExited, std::chrono::seconds(30)},
                          Case{"kill -SEGV $$", Outcome::kSignalled, std::chrono::seconds(30)},
                          Case{"sleep 60", Outcome::kTimedOut, std::chrono::seconds(2)}}) {
        const test::TempDir allowed, scratch;
        const std::string marker = test::unique_marker("orphan");
        test::MarkedProcessWatch watch(marker, scratch.path() / "seen");
        ProcessSpec spec = sh(orphan_script(marker, scratch.path() / "seen", c.then));
        spec.writable_only_under = allowed.path();
        spec.timeout = c.timeout;
        const ProcessResult r = run_process(spec);
        const bool gone_at_return = watch.pid() > 0 && process_gone(watch.pid());
        watch.stop();
        EXPECT_EQ(r.outcome, c.outcome) << c.then << ": " << r.describe();
        if (c.outcome == Outcome::kSignalled) {
            EXPECT_EQ(r.signal, SIGSEGV);
        }
        ASSERT_GT(watch.pid(), 0) << c.then << ": the setsid process was never seen";
        EXPECT_TRUE(gone_at_return) << c.then << ": " << watch.pid() << " outlived the command";
    }
}

TEST(SubprocessTest, HiddenFoldersAreEmptyButForWhatIsVisible) {
    const test::TempDir base;
    const auto project = base.path() / "project";
    std::filesystem::create_directories(project / "bin");
    std::filesystem::create_directories(project / "work");
    std::ofstream(project / "reference.txt") << "secret";
    const auto tool = project / "bin" / "tool";
    std::ofstream(tool) << "#!/bin/sh\necho tool ran\n";
    std::filesystem::permissions(tool, std::filesystem::perms::owner_all);
    // Reads, the visible program, a write in the work folder (inside the hidden one), an attempt
    // to uncover the folder again, and the capabilities left.
    ProcessSpec spec =
        sh("cat project/reference.txt; ls -A project project/bin; project/bin/tool; "
           "echo written > project/work/out.txt && cat project/work/out.txt; "
           "umount project; cat project/reference.txt; grep CapEff /proc/self/status");
    spec.working_directory = base.path();
    spec.writable_only_under = project / "work";
    spec.hidden = {project};
    spec.visible = {tool};
    const ProcessResult r = run_process(spec);
    EXPECT_FALSE(has_text(r.stdout_text, "secret")) << r.stdout_text;
    EXPECT_TRUE(has_text(r.stdout_text, "project:\nbin\nwork\n\nproject/bin:\ntool\n"))
        << r.stdout_text;
    EXPECT_TRUE(has_text(r.stdout_text, "tool ran\n")) << r.describe();
    EXPECT_TRUE(has_text(r.stdout_text, "written\n")) << r.describe();
    EXPECT_TRUE(has_text(r.stdout_text, "CapEff:\t0000000000000000")) << r.stdout_text;
    EXPECT_TRUE(std::filesystem::exists(project / "work" / "out.txt"));
    std::ifstream in(project / "reference.txt");
    std::string text;
    EXPECT_TRUE(std::getline(in, text) && text == "secret");
}

TEST(SubprocessTest, StdinIsEmpty) {
    // The child must not wait on the test's terminal.
    const ProcessResult r = run_process(sh("cat; echo done"));
    ASSERT_TRUE(r.ok()) << r.describe();
    EXPECT_EQ(r.stdout_text, "done\n");
}

TEST(SubprocessTest, FindExecutable) {
    const auto sh_path = find_executable("sh");
    ASSERT_TRUE(sh_path.has_value());
    EXPECT_TRUE(sh_path->is_absolute());
    EXPECT_EQ(sh_path->filename(), "sh");
    EXPECT_EQ(find_executable("/bin/sh"), std::filesystem::path("/bin/sh"));
    EXPECT_FALSE(find_executable("crosscheck-test-no-such-program-7f3a").has_value());
    EXPECT_FALSE(find_executable("/nonexistent/sh").has_value());
    EXPECT_FALSE(find_executable("/etc/passwd").has_value());  // not executable
    EXPECT_FALSE(find_executable("/bin").has_value());         // a folder
}

TEST(SubprocessTest, ShellQuoteRoundTripsThroughTheShell) {
    const std::vector<std::string> args = {"plain",
                                           "with space",
                                           "it's",
                                           "\"double\"",
                                           "",
                                           "$HOME `id` $(id)",
                                           "back\\slash",
                                           "*",
                                           "semi;colon&&|pipe",
                                           "new\nline",
                                           "'",
                                           "''",
                                           "tab\there",
                                           "--flag=value",
                                           "~user",
                                           "#not-a-comment",
                                           "!bang"};
    for (const auto& a : args) {
        const std::string quoted = shell_quote({a});
        const ProcessResult r = run_process(sh("printf %s " + quoted));
        ASSERT_TRUE(r.ok()) << quoted << ": " << r.describe();
        EXPECT_EQ(r.stdout_text, a) << "quoted as " << quoted;
    }
    // All together: the shell sees exactly as many words, each intact.
    const ProcessResult count = run_process(sh("set -- " + shell_quote(args) + "; echo $#"));
    ASSERT_TRUE(count.ok()) << count.describe();
    EXPECT_EQ(count.stdout_text, std::to_string(args.size()) + "\n");
    const ProcessResult all =
        run_process(sh("for a in " + shell_quote(args) + "; do printf '[%s]' \"$a\"; done"));
    ASSERT_TRUE(all.ok()) << all.describe();
    std::string want;
    for (const auto& a : args) want += "[" + a + "]";
    EXPECT_EQ(all.stdout_text, want);
}

TEST(SubprocessTest, ShellQuoteLeavesPlainWordsAlone) {
    EXPECT_EQ(shell_quote({"povray", "+Iscene.pov", "+W8", "File_Gamma=1.0"}),
              "povray +Iscene.pov +W8 File_Gamma=1.0");
    EXPECT_EQ(shell_quote({"a b"}), "'a b'");
    EXPECT_EQ(shell_quote({""}), "''");
}

}  // namespace
}  // namespace cc
