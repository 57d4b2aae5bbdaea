// The `setplay` command tested as a process: exit codes, stdout, stderr, files.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "hostile_text.hpp"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void spit(const fs::path& path, const std::string& content) {
  std::ofstream(path, std::ios::binary) << content;
}

std::string quote(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("setplay_cli_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    for (const auto& entry : fs::directory_iterator(fixtures())) fs::copy(entry.path(), dir_ / entry.path().filename());
  }
  void TearDown() override { fs::remove_all(dir_); }

  static fs::path fixtures() { return fs::path(SETPLAY_SOURCE_DIR) / "programs" / "cli" / "tests" / "fixtures"; }
  fs::path file(const std::string& name) const { return dir_ / name; }

  // Runs `setplay ARGS` in the temp folder, with `input` on stdin.
  Outcome run(const std::vector<std::string>& args, const std::string& input = "") const {
    spit(dir_ / "stdin.txt", input);
    return run_redirected(args, "<stdin.txt >stdout.txt 2>stderr.txt");
  }

  // As run, with the shell redirections given (stdout.txt and stderr.txt are read back).
  // `prefix` comes before the command in the same shell (`ulimit -v N && `).
  Outcome run_redirected(const std::vector<std::string>& args, const std::string& redirections,
                         const std::string& prefix = "") const {
    spit(dir_ / "stdout.txt", "");
    spit(dir_ / "stderr.txt", "");
    std::string command = "cd ";
    command += quote(dir_.string());
    command += " && ";
    command += prefix;
    command += quote(SETPLAY_BIN);
    for (const auto& arg : args) {
      command += ' ';
      command += quote(arg);
    }
    command += ' ';
    command += redirections;
    const int status = std::system(command.c_str());
    Outcome outcome;
    outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    outcome.out = slurp(dir_ / "stdout.txt");
    outcome.err = slurp(dir_ / "stderr.txt");
    return outcome;
  }

  fs::path dir_;
};

TEST_F(Cli, HelpAndVersionOnEveryCommand) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, {"check", "--help"}, {"fmt", "--help"}, {"convert", "--help"}, {"export", "--help"},
        {"preview", "--help"}, {"render", "--help"}, {"serve", "--help"}, {"eval", "--help"}, {"eval", "merge", "--help"}, {"select", "--help"}}) {
    const Outcome outcome = run(args);
    EXPECT_EQ(outcome.exit_code, 0) << args[0];
    EXPECT_NE(outcome.out.find("Usage"), std::string::npos) << outcome.out;
  }
  const Outcome version = run({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("setplay "), std::string::npos);
  EXPECT_EQ(run({"check", "--version"}).exit_code, 0);
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run({"no-such-command"}).exit_code, 2);
  EXPECT_EQ(run({"check"}).exit_code, 2);
  EXPECT_EQ(run({"check", "--profile", "nowhere", "x.setplay"}).exit_code, 2);
  EXPECT_EQ(run({"check", "--format", "yaml", "x.setplay"}).exit_code, 2);
  EXPECT_EQ(run({"fmt", "-w", "-"}).exit_code, 2);
  EXPECT_EQ(run({"fmt", "-w", "--check", "thesis_corner_fig47.setplay"}).exit_code, 2);
  EXPECT_EQ(run({"convert", "thesis_corner_fig47.setplay"}).exit_code, 2);  // --to missing
  EXPECT_EQ(run({"convert", "--to", "xml", "thesis_corner_fig47.setplay"}).exit_code, 2);
}

TEST_F(Cli, CheckThesisCornerHasNoErrors) {
  const Outcome outcome = run({"check", "thesis_corner_fig47.setplay"});
  EXPECT_EQ(outcome.exit_code, 0) << outcome.out << outcome.err;
  EXPECT_EQ(outcome.out.find("error:"), std::string::npos) << outcome.out;
}

TEST_F(Cli, CheckReportsAnUndeclaredRoleWithItsPlace) {
  const Outcome outcome = run({"check", "undeclared_role.setplay"});
  EXPECT_EQ(outcome.exit_code, 1);
  const std::regex expected(R"(undeclared_role\.setplay:7:59: error: [^\n]*recever[^\n]* \[E\d+\])");
  EXPECT_TRUE(std::regex_search(outcome.out, expected)) << outcome.out;
  EXPECT_NE(outcome.out.find("receiver"), std::string::npos) << "a did-you-mean hint: " << outcome.out;
}

TEST_F(Cli, CheckReportsEverySyntaxError) {
  const Outcome outcome = run({"check", "syntax_errors.setplay"});
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_TRUE(std::regex_search(outcome.out, std::regex(R"(syntax_errors\.setplay:4:25: error: .*\[E\d+\])")))
      << outcome.out;
  EXPECT_TRUE(std::regex_search(outcome.out, std::regex(R"(syntax_errors\.setplay:8:\d+: error: .*\[E\d+\])")))
      << outcome.out;
}

TEST_F(Cli, CheckReadsStdin) {
  const Outcome outcome = run({"check", "-"}, slurp(file("undeclared_role.setplay")));
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_NE(outcome.out.find("<stdin>:7:59: error:"), std::string::npos) << outcome.out;
}

TEST_F(Cli, CheckJsonFormatCountsFindings) {
  const Outcome outcome = run({"check", "--format", "json", "undeclared_role.setplay", "thesis_corner_fig47.setplay"});
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_NE(outcome.out.find("\"files\""), std::string::npos);
  EXPECT_TRUE(std::regex_search(outcome.out, std::regex(R"("errors": [1-9])"))) << outcome.out;
  EXPECT_TRUE(std::regex_search(outcome.out, std::regex(R"("line": 7)"))) << outcome.out;
  EXPECT_TRUE(std::regex_search(outcome.out, std::regex(R"("column": 59)"))) << outcome.out;
}

using setplay::hostile::missing_next_steps;

// The bound of a check of 40,000 such steps (5.7 MB): its virtual memory, which the
// kernel enforces (`ulimit -v`), so RSS is below it too. Under AddressSanitizer (`make
// test-asan`, whose setplay these tests then run) no `ulimit -v` can hold: ASan reserves
// terabytes of shadow address space at start. There the output's bounds are checked
// without it, and the out-of-memory test below is left out; the plain build runs both.
constexpr int kCheckVirtualKb = 256 * 1024;
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kUnderAddressSanitizer = true;
#else
constexpr bool kUnderAddressSanitizer = false;
#endif

TEST_F(Cli, CheckOf40000MissingStepsStaysWithinItsMemoryAndShowsTheFirst10000) {
  spit(file("steps20000.setplay"), missing_next_steps(20000));
  spit(file("steps40000.setplay"), missing_next_steps(40000));
  const std::string limit = kUnderAddressSanitizer ? "" : "ulimit -v " + std::to_string(kCheckVirtualKb) + " && ";
  std::size_t previous_size = 0;
  for (const char* name : {"steps20000.setplay", "steps40000.setplay"}) {
    const Outcome outcome = run_redirected({"check", name}, ">stdout.txt 2>stderr.txt", limit);
    EXPECT_EQ(outcome.exit_code, 1) << outcome.err;
    // Every finding is counted; 10,000 are shown, then one that says how many are not.
    std::size_t findings = 0;
    std::istringstream lines(outcome.out);
    std::string line, summary;
    while (std::getline(lines, line))
      if (line.find(": error: ") != std::string::npos || line.find(": warning: ") != std::string::npos) {
        ++findings;
        summary = line;
      }
    EXPECT_EQ(findings, 10001u);
    EXPECT_TRUE(std::regex_match(summary, std::regex(std::string(name) +
                                                     R"(:\d+:\d+: error: \d+ more findings not shown; only the first 10000 are \[E198\])")))
        << summary;
    EXPECT_NE(outcome.err.find(" error(s), "), std::string::npos) << outcome.err;
    // The same output at both sizes (the names and the numbers have as many digits):
    // it no longer grows with the file.
    if (previous_size != 0) {
      EXPECT_EQ(outcome.out.size(), previous_size);
    }
    previous_size = outcome.out.size();
    EXPECT_LT(outcome.out.size(), 3'000'000u);
  }
  // The JSON form has the same bound.
  const Outcome json = run_redirected({"check", "--format", "json", "steps40000.setplay"}, ">stdout.txt 2>stderr.txt", limit);
  EXPECT_EQ(json.exit_code, 1) << json.err;
  const std::size_t entries = static_cast<std::size_t>(std::count(json.out.begin(), json.out.end(), '{')) - 2;
  EXPECT_EQ(entries, 10001u);
  EXPECT_NE(json.out.find("\"E198\""), std::string::npos);
}

#if !defined(__SANITIZE_ADDRESS__)  // see kCheckVirtualKb
TEST_F(Cli, CheckOutOfMemoryEndsWithAClearMessageAndExitOne) {
  spit(file("steps.setplay"), missing_next_steps(400000));
  // Enough to start and read the 57 MB file, not to check it.
  const Outcome outcome = run_redirected({"check", "steps.setplay"}, ">stdout.txt 2>stderr.txt", "ulimit -v 120000 && ");
  EXPECT_EQ(outcome.exit_code, 1) << outcome.err;
  EXPECT_NE(outcome.err.find("setplay: out of memory"), std::string::npos) << outcome.err;
  EXPECT_EQ(outcome.err.find("terminate"), std::string::npos) << outcome.err;
  EXPECT_EQ(outcome.err.find("bad_alloc"), std::string::npos) << outcome.err;
}
#endif

TEST_F(Cli, CheckOfAMissingFileFailsWithItsName) {
  const Outcome outcome = run({"check", "absent.setplay"});
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_NE(outcome.err.find("absent.setplay"), std::string::npos) << outcome.err;
}

TEST_F(Cli, FmtPrintsTheCanonicalFormAndIsIdempotent) {
  const Outcome first = run({"fmt", "thesis_corner_fig47.setplay"});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.out.find(":directives (list"), std::string::npos);
  EXPECT_NE(first.out.find(":invertible false"), std::string::npos);
  spit(file("once.setplay"), first.out);
  EXPECT_EQ(run({"fmt", "once.setplay"}).out, first.out);
  EXPECT_EQ(run({"fmt", "--check", "once.setplay"}).exit_code, 0);
  const Outcome unformatted = run({"fmt", "--check", "thesis_corner_fig47.setplay"});
  EXPECT_EQ(unformatted.exit_code, 1);
  EXPECT_NE(unformatted.err.find("thesis_corner_fig47.setplay"), std::string::npos);
}

TEST_F(Cli, FmtWriteRewritesInPlace) {
  const std::string canonical = run({"fmt", "thesis_corner_fig47.setplay"}).out;
  const Outcome outcome = run({"fmt", "-w", "thesis_corner_fig47.setplay"});
  EXPECT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_EQ(slurp(file("thesis_corner_fig47.setplay")), canonical);
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_NE(entry.path().filename().string().rfind(".thesis", 0), 0u) << "temp file left: " << entry.path();
}

TEST_F(Cli, FmtNeverRewritesAFileThatDoesNotParse) {
  const std::string before = slurp(file("syntax_errors.setplay"));
  const Outcome outcome = run({"fmt", "-w", "syntax_errors.setplay"});
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_NE(outcome.err.find("syntax_errors.setplay:4:25: error:"), std::string::npos) << outcome.err;
  EXPECT_EQ(slurp(file("syntax_errors.setplay")), before);
}

TEST_F(Cli, ConvertRoundTripsThroughJson) {
  const Outcome json = run({"convert", "--to", "json", "thesis_corner_fig47.setplay"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_NE(json.out.find("\"setplays\""), std::string::npos);
  spit(file("corner.json"), json.out);
  const Outcome back = run({"convert", "--to", "setplay", "corner.json"});
  ASSERT_EQ(back.exit_code, 0) << back.err;
  EXPECT_EQ(back.out, run({"fmt", "thesis_corner_fig47.setplay"}).out);
  const Outcome from_stdin = run({"convert", "--to", "setplay", "-"}, json.out);
  EXPECT_EQ(from_stdin.out, back.out);
}

TEST_F(Cli, ConvertNamesTheBadJsonField) {
  spit(file("bad.json"), R"({"setplays": [{"name": "x", "steps": [{"id": "zero"}]}]})");
  const Outcome outcome = run({"convert", "--to", "setplay", "bad.json"});
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_NE(outcome.err.find("/setplays/0/steps/0/id"), std::string::npos) << outcome.err;
  spit(file("broken.json"), "{\"setplays\": [");
  EXPECT_EQ(run({"convert", "--to", "setplay", "broken.json"}).exit_code, 1);
}

TEST_F(Cli, ConvertWritesAnOutputFile) {
  const Outcome outcome = run({"convert", "--to", "json", "-o", "out.json", "thesis_corner_fig47.setplay"});
  EXPECT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_NE(slurp(file("out.json")).find("simpleCorner"), std::string::npos);
}

// The library's thesis corner and its scenario, as a user would pass them.
std::string library(const std::string& name) { return std::string(SETPLAY_SOURCE_DIR) + "/setplays/" + name; }

TEST_F(Cli, PreviewSummaryTellsTheStoryOfTheRun) {
  const Outcome outcome = run({"preview", library("thesis_corner.setplay"), "--scenario",
                               library("thesis_corner.scenario.json"), "--format", "summary"});
  EXPECT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_TRUE(std::regex_search(outcome.out, std::regex(R"(message <S0 \d+ \d+ \d+>)"))) << outcome.out;
  EXPECT_TRUE(std::regex_search(outcome.out, std::regex(R"(message <0 1>)"))) << outcome.out;
  EXPECT_NE(outcome.out.find("outcome: finished"), std::string::npos) << outcome.out;
}

TEST_F(Cli, PreviewAndEvalTakeTheAgentsSemantics) {
  const std::vector<std::string> preview = {"preview", library("thesis_corner.setplay"), "--scenario",
                                            library("thesis_corner.scenario.json")};
  const Outcome thesis = run(preview);
  ASSERT_EQ(thesis.exit_code, 0) << thesis.err;
  EXPECT_NE(thesis.out.find("\"semantics\":\"thesis\""), std::string::npos);
  std::vector<std::string> args = preview;
  args.insert(args.end(), {"--semantics", "fcportugal", "--format", "summary"});
  const Outcome library_run = run(args);
  EXPECT_NE(library_run.out.find(", fcportugal semantics)"), std::string::npos) << library_run.out;
  EXPECT_EQ(run({"preview", library("thesis_corner.setplay"), "--semantics", "cambada"}).exit_code, 2);

  const Outcome both = run({"eval", library("thesis_corner.setplay"), "--trials", "6", "--semantics", "both"});
  ASSERT_EQ(both.exit_code, 0) << both.err;
  EXPECT_NE(both.out.find("% correct thesis"), std::string::npos) << both.out;
  EXPECT_NE(both.out.find("% correct fcportugal"), std::string::npos) << both.out;
  const Outcome json_both =
      run({"eval", library("thesis_corner.setplay"), "--trials", "6", "--semantics", "both", "--format", "json"});
  ASSERT_EQ(json_both.exit_code, 0) << json_both.err;
  // {"fcportugal": {... "semantics": "fcportugal" ...}, "thesis": {...}}: only the agent's names itself.
  const auto thesis_at = json_both.out.find("\n  \"thesis\": {");
  ASSERT_NE(thesis_at, std::string::npos) << json_both.out;
  EXPECT_NE(json_both.out.rfind("\"semantics\": \"fcportugal\"", thesis_at), std::string::npos);
  EXPECT_EQ(json_both.out.find("\"semantics\"", thesis_at), std::string::npos);
  // The default is the thesis', byte for byte what it was without the option.
  EXPECT_EQ(run({"eval", library("thesis_corner.setplay"), "--trials", "6", "--format", "json"}).out,
            run({"eval", library("thesis_corner.setplay"), "--trials", "6", "--format", "json", "--semantics",
                 "thesis"}).out);
  EXPECT_EQ(run({"eval", library("thesis_corner.setplay"), "--semantics", "x"}).exit_code, 2);
}

TEST_F(Cli, PreviewTraceIsJsonLinesAndDeterministic) {
  const std::vector<std::string> args = {"preview", library("thesis_corner.setplay"), "--scenario",
                                         library("thesis_corner.scenario.json"), "--seed", "7"};
  const Outcome first = run(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.out.rfind("{\"type\":\"header\"", 0), 0u) << first.out.substr(0, 200);
  const auto last_line = first.out.substr(first.out.rfind('\n', first.out.size() - 2) + 1);
  EXPECT_NE(last_line.find("\"type\":\"summary\""), std::string::npos) << last_line;
  EXPECT_NE(first.out.find("\"type\":\"frame\""), std::string::npos);
  EXPECT_EQ(run(args).out, first.out) << "same file, scenario and seed must give the same bytes";
}

TEST_F(Cli, PreviewRefusesABadScenarioNamingTheField) {
  spit(file("bad.scenario.json"), R"({"opponents": [{"number": 1, "x": 0, "y": 0, "behaviour": "dance"}]})");
  const Outcome outcome = run({"preview", library("thesis_corner.setplay"), "--scenario", "bad.scenario.json"});
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_NE(outcome.err.find("behaviour"), std::string::npos) << outcome.err;
}

TEST_F(Cli, PreviewOfAFileWithErrorsShowsThem) {
  const Outcome outcome = run({"preview", "syntax_errors.setplay"});
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_NE(outcome.err.find("syntax_errors.setplay:4:25: error:"), std::string::npos) << outcome.err;
}

TEST_F(Cli, RenderWritesAnSvgFigure) {
  const Outcome outcome = run({"render", library("thesis_corner.setplay"), "--step", "1", "-o", "corner.svg"});
  EXPECT_EQ(outcome.exit_code, 0) << outcome.err;
  const std::string svg = slurp(file("corner.svg"));
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("receiver"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  const Outcome to_stdout = run({"render", library("thesis_corner.setplay"), "--step", "1"});
  EXPECT_EQ(to_stdout.exit_code, 0);
  EXPECT_EQ(to_stdout.out, svg) << "without -o the figure goes to stdout";
  EXPECT_EQ(run({"render", library("thesis_corner.setplay"), "--step", "9"}).exit_code, 1) << "no step 9";
}

TEST_F(Cli, PreviewAndRenderAskWhichSetplayOfSeveral) {
  spit(file("two.setplay"), slurp(library("thesis_corner.setplay")) + slurp(library("fivedpo_free_kick.setplay")));
  for (const std::string command : {"preview", "render"}) {
    const Outcome unnamed = run({command, "two.setplay"});
    EXPECT_EQ(unnamed.exit_code, 2) << command;
    EXPECT_NE(unnamed.err.find("choose one with --setplay: simpleCorner fivedpoFreeKick"), std::string::npos)
        << unnamed.err;
    const Outcome unknown = run({command, "two.setplay", "--setplay", "nope"});
    EXPECT_EQ(unknown.exit_code, 1) << command;
    EXPECT_NE(unknown.err.find("no setplay named `nope`"), std::string::npos) << unknown.err;
    EXPECT_NE(run({command, "two.setplay", "--setplay", "fivedpoFreeKick"}).exit_code, 2) << command;
  }
}

// ----------------------------------------------------------------- export and --target
TEST_F(Cli, ExportWritesWhatTheLibraryLoadsAndSaysWhatItRewrote) {
  spit(file("commented.setplay"), "; a coach's note\n" + slurp(file("thesis_corner_fig47.setplay")));
  const Outcome exported = run({"export", "--to", "fcportugal", "commented.setplay"});
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_EQ(exported.out.find(';'), std::string::npos) << exported.out;
  EXPECT_NE(exported.out.find("(setplay :name simpleCorner :id 0 :invertible false"), std::string::npos)
      << exported.out;
  EXPECT_TRUE(std::regex_search(exported.err,
                                std::regex(R"(commented\.setplay:2:1: warning: [^\n]*:id 0[^\n]*\[W304\])")))
      << exported.err;
  spit(file("exported.setplay"), exported.out);
  const Outcome checked = run({"check", "--target", "fcportugal", "exported.setplay"});
  EXPECT_EQ(checked.exit_code, 0) << checked.out << checked.err;
  EXPECT_EQ(checked.out.find("error:"), std::string::npos) << checked.out;
}

TEST_F(Cli, ExportToAFileIsAtomicAndStdinWorks) {
  const Outcome outcome = run({"export", "-o", "out.setplay", "-"}, slurp(file("thesis_corner_fig47.setplay")));
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_TRUE(outcome.out.empty());
  EXPECT_NE(slurp(file("out.setplay")).find(":id 0"), std::string::npos);
  EXPECT_NE(outcome.err.find("<stdin>:"), std::string::npos) << outcome.err;
}

TEST_F(Cli, ExportRefusesWhatTheLibraryCannotExpressAndWritesNothing) {
  std::string text = slurp(file("thesis_corner_fig47.setplay"));
  const std::string from = ":condition (playm ck_our)";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), ":condition (bowner :players (list cornerP))");
  spit(file("step0_role.setplay"), text);
  const Outcome outcome = run({"export", "--to", "fcportugal", "-o", "out.setplay", "step0_role.setplay"});
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_TRUE(std::regex_search(outcome.err,
                                std::regex(R"(step0_role\.setplay:\d+:\d+: error: role `cornerP` in step 0's condition[^\n]*\[W306\])")))
      << outcome.err;
  EXPECT_NE(outcome.err.find("note: condition step 0 on the play mode"), std::string::npos) << outcome.err;
  EXPECT_FALSE(fs::exists(file("out.setplay")));
  EXPECT_EQ(run({"export", "--to", "splanner", "step0_role.setplay"}).exit_code, 2);
}

TEST_F(Cli, CheckTargetMakesErrorsOfWhatTheLibraryRefuses) {
  spit(file("commented.setplay"), "; a coach's note\n" + slurp(file("thesis_corner_fig47.setplay")));
  const Outcome plain = run({"check", "commented.setplay"});
  EXPECT_EQ(plain.exit_code, 0) << plain.out;
  EXPECT_NE(plain.out.find("warning: setplay `simpleCorner` has no `:id`"), std::string::npos) << plain.out;
  const Outcome target = run({"check", "--target", "fcportugal", "commented.setplay"});
  EXPECT_EQ(target.exit_code, 1);
  EXPECT_NE(target.out.find("commented.setplay:1:1: error: 1 `;` comment(s)"), std::string::npos) << target.out;
  EXPECT_NE(target.out.find("error: setplay `simpleCorner` has no `:id`"), std::string::npos) << target.out;
  EXPECT_EQ(run({"check", "--target", "splanner", "commented.setplay"}).exit_code, 2);
}

TEST_F(Cli, TheProfileComesFromTheOptionTheSiblingScenarioOrTheCoordinates) {
  const fs::path library = fs::path(SETPLAY_SOURCE_DIR) / "setplays";
  fs::copy(library / "cambada_corner_kick.setplay", file("mid.setplay"));
  const auto field_of = [&](const std::vector<std::string>& args) {
    const Outcome outcome = run(args);
    const std::size_t at = outcome.out.find(" on ");
    return at == std::string::npos ? outcome.err : outcome.out.substr(at + 4, outcome.out.find(' ', at + 4) - at - 4);
  };
  // A Middle-Size play without a scenario: its coordinates say msl.
  EXPECT_EQ(field_of({"preview", "--format", "summary", "mid.setplay"}), "msl");
  EXPECT_EQ(field_of({"preview", "--format", "summary", "--profile", "rcss2d", "mid.setplay"}), "rcss2d");
  // A scenario beside the file names the field, whatever the coordinates, and is the one
  // preview runs (as eval does).
  spit(file("mid.scenario.json"), R"({"profile": "rcss2d", "playMode": "ck_our", "ball": {"x": 8.85, "y": 5.85},
    "ourPlayers": [{"number": 2, "x": 9.1, "y": 6.1}, {"number": 3, "x": 6, "y": 2.8}, {"number": 4, "x": 4.5, "y": -1.5}]})");
  EXPECT_EQ(field_of({"preview", "--format", "summary", "mid.setplay"}), "rcss2d");
  EXPECT_EQ(run({"preview", "--format", "summary", "mid.setplay"}).out.rfind("scenario: mid.scenario.json (beside the file)\n", 0), 0u);
  fs::remove(file("mid.scenario.json"));
  // check validates named regions and geometry on the chosen field.
  const Outcome chosen = run({"check", "mid.setplay"});
  EXPECT_EQ(chosen.exit_code, 0) << chosen.out;
  EXPECT_EQ(chosen.out.find("W245"), std::string::npos) << "no point outside the msl field: " << chosen.out;
}

// ---------------------------------------------------------------- issue 12 regressions

// D12: a full disk must not end in success (a truncated file and exit 0).
TEST_F(Cli, WriteErrorsOnStdoutExitOne) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  const std::vector<std::vector<std::string>> commands = {
      {"fmt", "thesis_corner_fig47.setplay"},
      {"convert", "--to", "json", "thesis_corner_fig47.setplay"},
      {"check", "--format", "json", "thesis_corner_fig47.setplay"},
      {"render", library("thesis_corner.setplay"), "--step", "1"},
      {"preview", library("thesis_corner.setplay"), "--scenario", library("thesis_corner.scenario.json")},
      {"--help"}};
  for (const auto& args : commands) {
    ASSERT_EQ(run(args).exit_code, 0) << args[0] << " must succeed into a file";
    const Outcome full = run_redirected(args, "</dev/null >/dev/full 2>stderr.txt");
    EXPECT_EQ(full.exit_code, 1) << args[0];
    EXPECT_NE(full.err.find("writing the output failed"), std::string::npos) << args[0] << ": " << full.err;
  }
}

// D10: the 64 MiB limit holds while reading; /dev/zero grew to 1.4 GB and aborted.
TEST_F(Cli, AnEndlessInputStopsAtTheSizeLimit) {
  const Outcome zero = run({"check", "/dev/zero"});
  EXPECT_EQ(zero.exit_code, 1);
  EXPECT_NE(zero.err.find("/dev/zero: input larger than 64 MiB"), std::string::npos) << zero.err;
  const Outcome piped = run_redirected({"check", "-"}, "</dev/zero >stdout.txt 2>stderr.txt");
  EXPECT_EQ(piped.exit_code, 1);
  EXPECT_NE(piped.err.find("<stdin>: input larger than 64 MiB"), std::string::npos) << piped.err;
  {
    std::ofstream big(file("big.setplay"), std::ios::binary);
    big.seekp((64 << 20) + 1);  // sparse: refused by its size, never read
    big.put(' ');
  }
  const Outcome big = run({"fmt", "big.setplay"});
  EXPECT_EQ(big.exit_code, 1);
  EXPECT_NE(big.err.find("big.setplay: input larger than 64 MiB"), std::string::npos) << big.err;
}

// D8: `(setplay)` was printed as `(setplay :name  ...`, which does not parse.
TEST_F(Cli, FmtNeverWritesTextItCannotReadBack) {
  spit(file("nameless.setplay"), "(setplay)\n");
  const Outcome outcome = run({"fmt", "-w", "nameless.setplay"});
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_NE(outcome.err.find("E127"), std::string::npos) << outcome.err;
  EXPECT_EQ(slurp(file("nameless.setplay")), "(setplay)\n");
  EXPECT_EQ(run({"fmt", "nameless.setplay"}).out, "");
}

// D13: the link stays a link and its target gets the new text.
TEST_F(Cli, FmtWriteFollowsASymlink) {
  fs::create_directories(file("elsewhere"));
  fs::copy(file("thesis_corner_fig47.setplay"), file("elsewhere/real.setplay"));
  fs::create_symlink("elsewhere/real.setplay", file("link.setplay"));
  const std::string canonical = run({"fmt", "thesis_corner_fig47.setplay"}).out;
  const Outcome outcome = run({"fmt", "-w", "link.setplay"});
  EXPECT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(file("link.setplay"))));
  EXPECT_EQ(slurp(file("elsewhere/real.setplay")), canonical);
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_NE(entry.path().filename().string().rfind(".link", 0), 0u) << "temp file left: " << entry.path();
}

// D13: like an editor, fmt -w leaves a file without write permission alone (root too).
TEST_F(Cli, FmtWriteRefusesAReadOnlyFile) {
  const fs::path path = file("thesis_corner_fig47.setplay");
  const std::string before = slurp(path);
  fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  const Outcome outcome = run({"fmt", "-w", "thesis_corner_fig47.setplay"});
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_NE(outcome.err.find("thesis_corner_fig47.setplay: is read-only"), std::string::npos) << outcome.err;
  EXPECT_EQ(slurp(path), before);
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
}

// D15: temp files of a killed writer are removed by the next write of that file, and
// nothing that merely looks alike.
TEST_F(Cli, FmtWriteRemovesStaleTempFilesOfThatFileOnly) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // `child` is now a PID no process has
  const std::string dead = std::to_string(child), alive = std::to_string(::getpid());
  const std::string base = ".thesis_corner_fig47.setplay.tmp-";
  const std::vector<std::string> stale = {base + dead + "-a1B2c3", base + alive + "-0ld0ne"};
  const std::vector<std::string> kept = {base + alive + "-fresh1", ".other.setplay.tmp-" + dead + "-a1B2c3",
                                         base + dead + "-toolong7", ".thesis_corner_fig47.setplay.AbC123"};
  for (const auto& name : stale) spit(file(name), "partial");
  for (const auto& name : kept) spit(file(name), "partial");
  const auto two_hours_ago = fs::file_time_type::clock::now() - std::chrono::hours(2);
  fs::last_write_time(file(base + alive + "-0ld0ne"), two_hours_ago);
  const Outcome outcome = run({"fmt", "-w", "thesis_corner_fig47.setplay"});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  for (const auto& name : stale) EXPECT_FALSE(fs::exists(file(name))) << name;
  for (const auto& name : kept) EXPECT_TRUE(fs::exists(file(name))) << name;
}

// D9: a role the parser accepts survives text -> JSON -> text.
TEST_F(Cli, ConvertKeepsARoleNamedWithALeadingDigit) {
  spit(file("digit.setplay"),
       "(setplay :name a :players (list 3x) :steps (seq (step :id 0 :participants (list 3x) "
       ":leadPlayer 3x :transitions (list (finish)))))\n");
  const Outcome json = run({"convert", "--to", "json", "digit.setplay"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  spit(file("digit.json"), json.out);
  const Outcome back = run({"convert", "--to", "setplay", "digit.json"});
  ASSERT_EQ(back.exit_code, 0) << back.err;
  EXPECT_EQ(back.out, run({"fmt", "digit.setplay"}).out);
}

// D1 and D11: deep or unfit JSON is a clean error (was SIGSEGV at 20,000 levels, and
// 1e999 an uncaught exception, rc 134).
TEST_F(Cli, HostileJsonGivesCleanErrors) {
  std::string deep = R"({"setplays":[{"name":"a","abortCond":)";
  for (int i = 0; i < 20000; ++i) deep += R"({"cond":"not","operands":[)";
  deep += R"({"cond":"true"})";
  for (int i = 0; i < 20000; ++i) deep += "]}";
  deep += "}]}";
  spit(file("deep.json"), deep);
  const Outcome nested = run({"convert", "--to", "setplay", "deep.json"});
  EXPECT_EQ(nested.exit_code, 1);
  EXPECT_NE(nested.err.find("deep.json: error: /setplays/0/abortCond/operands/0/"), std::string::npos)
      << nested.err.substr(0, 300);
  EXPECT_NE(nested.err.find("nested deeper than"), std::string::npos) << nested.err.substr(0, 300);

  spit(file("huge.json"), R"({"setplays":[{"name":"a","id":1e999}]})");
  const Outcome huge = run({"convert", "--to", "setplay", "huge.json"});
  EXPECT_EQ(huge.exit_code, 1);
  EXPECT_NE(huge.err.find("/setplays/0/id: the number 1e999 does not fit"), std::string::npos) << huge.err;

  spit(file("huge.scenario.json"), R"({"ball":{"x":1e999,"y":0}})");
  const Outcome scenario =
      run({"preview", library("thesis_corner.setplay"), "--scenario", "huge.scenario.json"});
  EXPECT_EQ(scenario.exit_code, 1);
  EXPECT_NE(scenario.err.find("/ball/x: the number 1e999 does not fit"), std::string::npos) << scenario.err;
}


// ----------------------------------------------------------------------------- setplay eval

TEST_F(Cli, EvalGivesTheSameBytesForAnyJobsAndForMergedShards) {
  const std::string corner = library("thesis_corner.setplay");
  const Outcome one = run({"eval", corner, "--trials", "60", "--jobs", "1", "--format", "json"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_TRUE(one.err.empty()) << "no progress bar when stderr is not a terminal: " << one.err;
  const Outcome two = run({"eval", corner, "--trials", "60", "--jobs", "2", "--format", "json"});
  EXPECT_EQ(two.out, one.out);
  std::vector<std::string> merge_args{"eval", "merge"};
  for (int k = 0; k < 4; ++k) {
    const std::string part = "part" + std::to_string(k) + ".json";
    const Outcome shard = run({"eval", corner, "--trials", "60", "--shard", std::to_string(k) + "/4", "--format",
                               "json", "-o", part});
    ASSERT_EQ(shard.exit_code, 0) << shard.err;
    merge_args.push_back(part);
  }
  merge_args.insert(merge_args.end(), {"--format", "json"});
  const Outcome merged = run(merge_args);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(merged.out, one.out);
  merge_args.erase(merge_args.begin() + 3);  // part1.json left out
  const Outcome missing = run(merge_args);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("shard 1/4 is missing"), std::string::npos) << missing.err;
}

TEST_F(Cli, EvalTrialIIsPreviewTrialI) {
  const std::string corner = library("thesis_corner.setplay");
  const std::string scenario = library("thesis_corner.scenario.json");
  for (const char* trial : {"0", "7"}) {
    // Trial i of base seed b is the first trial of base seed b + i.
    const Outcome alone = run({"preview", corner, "--scenario", scenario, "--seed", "40", "--trial", trial,
                               "--format", "summary"});
    const Outcome inside = run({"eval", corner, "--scenario", scenario, "--trials", "1", "--seed",
                                std::to_string(40 + std::stoi(trial)), "--format", "json"});
    ASSERT_EQ(inside.exit_code, 0) << inside.err;
    const std::regex cycles("after ([0-9]+) cycles");
    std::smatch match;
    ASSERT_TRUE(std::regex_search(alone.out, match, cycles)) << alone.out;
    EXPECT_NE(inside.out.find("\"mean\": " + match[1].str() + ".0,"), std::string::npos)
        << "trial " << trial << " took " << match[1] << " cycles alone:\n" << inside.out;
  }
}

TEST_F(Cli, EvalTableHasCambadasColumnsForAFolder) {
  fs::create_directories(file("plays"));
  for (const char* name : {"thesis_corner.setplay", "thesis_corner.scenario.json", "fivedpo_free_kick.setplay",
                           "fivedpo_free_kick.scenario.json"})
    fs::copy(library(name), file("plays") / name);
  const Outcome table = run({"eval", "plays", "--trials", "20"});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("\nset piece "), std::string::npos) << table.out;
  for (const char* column : {"occurrences", "correct", "% correct", "95 % interval", "result of the set piece", "goal",
                             "on target", "kept 5 s", "lost", "our shots", "saves", "most common failure"})
    EXPECT_NE(table.out.find(column), std::string::npos) << column;
  EXPECT_NE(table.out.find("fivedpoFreeKick"), std::string::npos);
  EXPECT_NE(table.out.find("simpleCorner"), std::string::npos);
  EXPECT_NE(table.out.find("step funnel"), std::string::npos);
  const Outcome csv = run({"eval", "plays", "--trials", "20", "--format", "csv"});
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 3) << csv.out;
}

TEST_F(Cli, EvalRefusesBadInputClearly) {
  const std::string corner = library("thesis_corner.setplay");
  EXPECT_EQ(run({"eval", corner, "--trials", "0"}).exit_code, 2);
  EXPECT_EQ(run({"eval", corner, "--trials", "100000001"}).exit_code, 2);
  const Outcome shard = run({"eval", corner, "--shard", "4/4"});
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_NE(shard.err.find("K/N"), std::string::npos) << shard.err;
  EXPECT_EQ(run({"eval"}).exit_code, 2);
  spit(file("bad.scenario.json"), R"({"profile": "rcss2d", "variations": {"ourJitter": "lots"}})");
  const Outcome bad = run({"eval", corner, "--scenario", "bad.scenario.json"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("bad.scenario.json: error: /variations/ourJitter: expected a number"), std::string::npos)
      << bad.err;
  fs::create_directories(file("empty"));
  const Outcome empty = run({"eval", "empty"});
  EXPECT_EQ(empty.exit_code, 1);
  EXPECT_NE(empty.err.find("no .setplay files"), std::string::npos) << empty.err;
  spit(file("old.json"), "{\"trials\": 3, \"plays\": []}");
  const Outcome old = run({"eval", "merge", "old.json"});
  EXPECT_EQ(old.exit_code, 1);
  EXPECT_NE(old.err.find("old.json: error: /formatVersion: missing: a result of an older setplay eval"),
            std::string::npos)
      << old.err;
  spit(file("junk.json"), "{\"formatVersion\": 2, \"possessionSeconds\": 5, \"measures\": false, \"trials\": 3}");
  const Outcome junk = run({"eval", "merge", "junk.json"});
  EXPECT_EQ(junk.exit_code, 1);
  EXPECT_NE(junk.err.find("junk.json: error: /plays: missing"), std::string::npos) << junk.err;
  EXPECT_EQ(run({"eval", corner, "--possession", "601"}).exit_code, 2);
  // Real trials' case base has one writer at a time.
  const Outcome cbr_jobs = run({"eval", corner, "--engine", "rcssserver", "--cbr", "cbr.conf", "--jobs", "2"});
  EXPECT_EQ(cbr_jobs.exit_code, 2);
  EXPECT_NE(cbr_jobs.err.find("--cbr is read and written by one trial at a time"), std::string::npos) << cbr_jobs.err;
  // A kept real trial's folder that is none, and --open-trial with a FILE.
  fs::create_directories(file("no_trial"));
  const Outcome no_trial = run({"preview", "--open-trial", "no_trial"});
  EXPECT_EQ(no_trial.exit_code, 1);
  EXPECT_NE(no_trial.err.find("roster.json: cannot read"), std::string::npos) << no_trial.err;
  EXPECT_EQ(run({"preview", corner, "--open-trial", "no_trial"}).exit_code, 2);
  EXPECT_EQ(run({"preview"}).exit_code, 2);
}

// Without the 2D stack, real trials say what is missing and what to run (docs/rcss.md).
TEST_F(Cli, RealTrialsWithoutTheStackSayWhatToRun) {
  const std::string corner = library("thesis_corner.setplay");
  ::setenv("SETPLAY_RCSS_PREFIX", file("no-stack").c_str(), 1);
  const Outcome no_prefix = run({"eval", corner, "--engine", "rcssserver", "--trials", "2"});
  const Outcome no_prefix_preview = run({"preview", corner, "--engine", "rcssserver", "--trial", "0"});
  ::unsetenv("SETPLAY_RCSS_PREFIX");
  EXPECT_EQ(no_prefix.exit_code, 1);
  EXPECT_NE(no_prefix.err.find("rcss.env not found: run tools/scripts/setup-rcss.sh"), std::string::npos) << no_prefix.err;
  EXPECT_EQ(no_prefix_preview.exit_code, 1);
  EXPECT_NE(no_prefix_preview.err.find("run tools/scripts/setup-rcss.sh"), std::string::npos) << no_prefix_preview.err;
  EXPECT_EQ(no_prefix.out, "");
  // The programs there, but this build has no player (it was built without librcsc).
  fs::create_directories(file("stack/bin"));
  fs::create_directories(file("stack/helios"));
  for (const char* program : {"stack/bin/rcssserver", "stack/helios/sample_player"}) {
    spit(file(program), "#!/bin/sh\nexit 0\n");
    fs::permissions(file(program), fs::perms::owner_all);
  }
  spit(file("stack/rcss.env"), "RCSS_PREFIX=" + file("stack").string() + "\nHELIOS_BIN=" + file("stack/helios").string() + "\n");
  ::setenv("SETPLAY_RCSS_PREFIX", file("stack").c_str(), 1);
  const Outcome no_player = run({"eval", corner, "--engine", "rcssserver", "--trials", "2"});
  ::unsetenv("SETPLAY_RCSS_PREFIX");
  EXPECT_EQ(no_player.exit_code, 1);
  if (!fs::exists(fs::path(SETPLAY_BIN).parent_path() / "setplay-helios-player"))
    EXPECT_NE(no_player.err.find("setplay-helios-player is missing: this build has no librcsc"), std::string::npos)
        << no_player.err;
  else  // a build with librcsc: the stand-in server ends at once, and the trials are errors
    EXPECT_NE(no_player.out.find("error"), std::string::npos) << no_player.out << no_player.err;
}

// Issue 25 §7: the paper's Tables 5-8 over eval's trials, integer sums: shards merged
// give the single run's bytes, and the table shows them under each play.
TEST_F(Cli, EvalMeasuresOfShardsMergeIntoTheSingleRunsBytes) {
  const std::string corner = library("cambada_corner_kick.setplay");
  const Outcome single = run({"eval", corner, "--trials", "30", "--jobs", "2", "--measures", "--format", "json"});
  ASSERT_EQ(single.exit_code, 0) << single.err;
  EXPECT_NE(single.out.find("\"ballDistanceMm\""), std::string::npos) << single.out;
  for (const char* k : {"0/2", "1/2"}) {
    const std::string out = std::string("part") + k[0] + ".json";
    ASSERT_EQ(run({"eval", corner, "--trials", "30", "--jobs", "1", "--measures", "--shard", k, "--format", "json", "-o",
                   out}).exit_code,
              0);
  }
  const Outcome merged = run({"eval", "merge", "part1.json", "part0.json", "--format", "json"});
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(merged.out, single.out);
  const Outcome table = run({"eval", "merge", "part1.json", "part0.json"});
  EXPECT_NE(table.out.find("(seed 000, Tables 5-8)"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("ball (Table 8)"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("toucher"), std::string::npos) << table.out;
  // A shard without the measures is not of the same run.
  ASSERT_EQ(run({"eval", corner, "--trials", "30", "--shard", "1/2", "--format", "json", "-o", "plain.json"}).exit_code, 0);
  const Outcome mixed = run({"eval", "merge", "part0.json", "plain.json"});
  EXPECT_EQ(mixed.exit_code, 1);
  EXPECT_NE(mixed.err.find("measures"), std::string::npos) << mixed.err;
}

TEST_F(Cli, AnInterruptedEvalStopsPromptlyAndWritesNothing) {
  const std::string command = "cd " + quote(dir_.string()) + " || exit 1; " + quote(SETPLAY_BIN) + " eval " +
                              quote(library("thesis_corner.setplay")) +
                              " --trials 100000000 --jobs 2 -o out.json 2>stderr.txt & pid=$!; sleep 1; kill -INT $pid; "
                              "wait $pid; echo $? > status.txt";
  ASSERT_EQ(std::system(command.c_str()), 0);  // 1e8 trials: only the signal ends it in time
  EXPECT_EQ(slurp(file("status.txt")), "1\n");
  EXPECT_FALSE(fs::exists(file("out.json")));
  EXPECT_NE(slurp(file("stderr.txt")).find("interrupted; nothing written"), std::string::npos);
}

TEST_F(Cli, EvalRecordsCasesAndSelectRanksTheBetterPlayFirst) {
  fs::create_directories(file("plays"));
  for (const char* name : {"thesis_corner.setplay", "thesis_corner.scenario.json"})
    fs::copy(library(name), file("plays") / name);
  // A second corner that aborts at once in the same situation.
  spit(file("plays/dud.setplay"), R"((setplay :name dudCorner :id 5
  :players (list (playerRole :roleName taker))
  :steps (seq (step :id 0 :waitTime 1 :abortTime 10
    :condition (playm ck_our)
    :participants (list (at (playerRole :roleName taker) (pt :x 51.5 :y 33.5)))
    :transitions (list (finish :condition (false))))))
)");
  fs::copy(file("plays/thesis_corner.scenario.json"), file("plays/dud.scenario.json"));
  const Outcome eval = run({"eval", "plays", "--trials", "30", "--update-cases", "cbr.conf", "--adversary", "helios"});
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  const std::string cases = slurp(file("cbr.conf"));
  EXPECT_NE(cases.find("(case :setplayName dudCorner :transverse rightwing :longitudinal their_back :radial mid "
                       ":gameMode ck_our :adversary helios :numTries 30 :numFail 30"),
            std::string::npos)
      << cases;
  EXPECT_NE(cases.find("(case :setplayName simpleCorner"), std::string::npos) << cases;

  const Outcome select = run({"select", "plays", "--cases", "cbr.conf", "--scenario", "plays/thesis_corner.scenario.json",
                              "--adversary", "helios"});
  ASSERT_EQ(select.exit_code, 0) << select.err;
  EXPECT_TRUE(std::regex_search(select.out, std::regex(R"(\n1\.\s+simpleCorner\s)"))) << select.out;
  EXPECT_TRUE(std::regex_search(select.out, std::regex(R"(\n2\.\s+dudCorner\s)"))) << select.out;

  const Outcome kick_off = run({"select", "plays", "--cases", "cbr.conf", "--situation",
                                "transverse=middle,longitudinal=our_front,radial=far,gameMode=ko_our"});
  ASSERT_EQ(kick_off.exit_code, 0) << kick_off.err;
  EXPECT_NE(kick_off.out.find("-   dudCorner does not apply"), std::string::npos) << kick_off.out;

  spit(file("broken.conf"), cases + "(case :setplayName x :numTries many)\n");
  const Outcome broken = run({"select", "plays", "--cases", "broken.conf", "--scenario", "plays/dud.scenario.json"});
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_NE(broken.err.find("broken.conf:3:"), std::string::npos) << broken.err;
  EXPECT_NE(broken.err.find("expected a non-negative integer after `:numTries`"), std::string::npos) << broken.err;
  EXPECT_EQ(run({"select", "plays", "--cases", "cbr.conf"}).exit_code, 2) << "a situation is needed";
  EXPECT_EQ(run({"select", "plays", "--cases", "cbr.conf", "--situation", "transverse=sideways"}).exit_code, 2);
}

// Issue 25: `preview --trial i` is eval's trial i, with the scenario eval takes (the one
// beside the file) when none is given.
TEST_F(Cli, PreviewTrialIsEvalsTrialWithTheSameScenario) {
  // The corner with the second lane defended (a calibration situation), beside the file
  // as its own scenario: it loses the ball now and then.
  fs::copy_file(library("thesis_corner.setplay"), file("fk.setplay"));
  fs::copy_file(std::string(SETPLAY_SOURCE_DIR) + "/libs/eval/calibration/situations/thesis_corner.lane.scenario.json",
                file("fk.scenario.json"));
  const Outcome eval = run({"eval", file("fk.setplay").string(), "--trials", "200"});
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  std::smatch lost;
  ASSERT_TRUE(std::regex_search(eval.out, lost, std::regex(R"(ballLost \((\w+)\) in step (\d) +\d+ +[\d.]+ % +e\.g\. trial (\d+))")))
      << eval.out;
  const Outcome preview = run({"preview", file("fk.setplay").string(), "--trial", lost[3].str(), "--format", "summary"});
  EXPECT_NE(preview.out.find("scenario: "), std::string::npos);
  EXPECT_NE(preview.out.find("fk.scenario.json (beside the file)"), std::string::npos) << preview.out;
  EXPECT_NE(preview.out.find("ball_lost"), std::string::npos) << "eval's trial " << lost[3] << " lost the ball:\n"
                                                                << preview.out;
  EXPECT_NE(preview.out.find("eval counts trial " + lost[3].str() + " as: ballLost (" + lost[1].str() + ") in step " +
                             lost[2].str() + "; result: lost\n"),
            std::string::npos)
      << preview.out;
}

TEST_F(Cli, TuiWithoutATerminalSaysSoOnceAndFails) {
  const Outcome out = run({"tui", library("thesis_corner.setplay")});
  EXPECT_EQ(out.exit_code, 1);
  EXPECT_EQ(out.err, "setplay tui: needs a terminal (stdin and stdout are not one)\n");
}

TEST_F(Cli, TheHelpSummaryNamesEveryCommand) {
  const Outcome help = run({"--help"});
  ASSERT_EQ(help.exit_code, 0);
  const std::string summary = help.out.substr(0, help.out.find('\n'));
  const std::size_t listed = help.out.find("Subcommands:");
  ASSERT_NE(listed, std::string::npos) << help.out;
  std::istringstream lines(help.out.substr(listed));
  std::string line;
  std::getline(lines, line);
  int commands = 0;
  while (std::getline(lines, line) && line.size() > 2 && line[0] == ' ') {
    const std::string name = line.substr(2, line.find(' ', 2) - 2);
    EXPECT_NE(summary.find(name), std::string::npos) << name << " is not in: " << summary;
    ++commands;
  }
  EXPECT_GE(commands, 10);
}

// Every ```console block of the README is a test: each `$ build/bin/setplay ...` line is
// run (through sh, in a folder that shows the repository's files, so a pipe or an
// `-o FILE` works as printed) and must print exactly the lines under it, stdout and
// stderr as a terminal shows them. Left out, by name: the interactive `tui` and `serve`,
// which their own tmux and browser tests drive.
struct ConsoleCommand {
  std::string command, shown;
};

std::vector<ConsoleCommand> readme_console_commands(const std::string& readme) {
  std::vector<ConsoleCommand> commands;
  std::size_t at = 0;
  while ((at = readme.find("```console\n", at)) != std::string::npos) {
    const std::size_t begin = at + 11, end = readme.find("```", begin);
    std::istringstream block(readme.substr(begin, end - begin));
    for (std::string line; std::getline(block, line);) {
      if (line.rfind("$ ", 0) == 0) commands.push_back({line.substr(2), ""});
      else if (!commands.empty()) commands.back().shown += line + "\n";
    }
    at = end + 3;
  }
  return commands;
}

TEST_F(Cli, EveryReadmeConsoleBlockIsWhatTheProgramPrints) {
  const fs::path source(SETPLAY_SOURCE_DIR);
  const std::string readme = slurp(source / "README.md");
  for (const char* folder : {"libs", "programs", "tools", "tests", "setplays", "docs", "examples"})
    fs::create_symlink(source / folder, dir_ / folder);
  fs::create_directories(dir_ / "build" / "bin");
  fs::create_symlink(fs::path(SETPLAY_BIN), dir_ / "build" / "bin" / "setplay");
  int ran = 0;
  for (const ConsoleCommand& c : readme_console_commands(readme)) {
    const std::string prefix = "build/bin/setplay ";
    ASSERT_EQ(c.command.rfind(prefix, 0), 0u) << "a README command that is not ours: " << c.command;
    const std::string verb = c.command.substr(prefix.size(), c.command.find(' ', prefix.size()) - prefix.size());
    if (verb == "tui" || verb == "serve") continue;
    const std::string shell = "cd " + quote(dir_.string()) + " && sh -c " + quote(c.command) + " > console.txt 2>&1";
    std::system(shell.c_str());
    EXPECT_EQ(slurp(dir_ / "console.txt"), c.shown) << "$ " << c.command;
    ++ran;
  }
  EXPECT_GE(ran, 6) << "the README's tour lost its examples";
}

}  // namespace
