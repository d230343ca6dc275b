// Every way the input can be wrong ends in exit code 2 and one stderr line naming the problem;
// an action that cannot be done ends in exit code 1 and its failure's name.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "e2e_data.hpp"

namespace cutpour {
namespace {

using namespace testing;

struct BadInput {
  std::string input;    ///< a designator or the command-line arguments
  std::string message;  ///< a piece of the one stderr line
};

TEST(CliErrors, BadDesignatorsExitTwoWithOneLine) {
  const std::string bread = "(object (an object (type bread)))";
  const std::vector<BadInput> cases = {
      {"(an action (type cutting) " + bread, "designator:1:"},  // line:column
      {"(an action (type cutting) " + bread, "missing ')'"},
      {"(an action (type frobbing))", "unknown action type 'frobbing'"},
      {"(an action (type cutting) " + bread + " (colour red))", "no property 'colour'"},
      {"(an action (type cutting) " + bread + " (arm 3))", "arm must be one of left, right"},
      {"(an action (type cutting) (object (an object (type unicorn))))",
       "unknown object type 'unicorn'"},
      {"(an action (type cutting) " + bread + " (slice-thickness 0.5) (slice-count 3))",
       "slice-thickness must be in [0.002, 0.2] m, got 0.5"},
      {"(an action (type cutting) " + bread + " (arm left) (holding-arm left))", "holding-arm"},
      {"(an action (type cutting) " + bread + " (slice-thickness nan))", "slice-thickness"},
  };
  for (const BadInput& c : cases) {
    const CliResult r = resolve_cli(shipped_scene("cut-bread-sink"), c.input);
    EXPECT_EQ(r.exit_code, 2) << c.input;
    EXPECT_EQ(line_count(r.err), 1) << c.input << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.input << ": " << r.err;
  }
}

TEST(CliErrors, BadFilesAndFlagsExitTwoWithOneLine) {
  const TempDir dir("errors_files");
  const std::string malformed = dir.write("malformed.yaml", "objects: [\n");
  const std::string missing = dir / "missing.yaml";
  const std::vector<BadInput> cases = {
      {"resolve --scene " + missing + " " + shell_quote(kCutBread), missing},
      {"resolve --scene " + malformed + " " + shell_quote(kCutBread), malformed + ":2:"},
      {"resolve --frobnicate --scene " + malformed + " " + shell_quote(kCutBread), "--frobnicate"},
      {"perform --scene " + missing + " " + shell_quote(kCutBread), missing},
      {"demo --only no-such-setup", "no-such-setup"},
      {"demo --setups " + missing, missing},
  };
  for (const BadInput& c : cases) {
    const CliResult r = run_cli(c.input);
    EXPECT_EQ(r.exit_code, 2) << c.input;
    EXPECT_EQ(line_count(r.err), 1) << c.input << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.input << ": " << r.err;
  }
}

TEST(CliErrors, ImpossibleActionsExitOneNamingTheFailure) {
  const TempDir dir("errors_failures");
  struct Impossible {
    std::string scene, designator, failure;
  };
  const std::vector<Impossible> cases = {
      {shipped_scene("cut-bread-sink"),
       "(an action (type cutting) (object (an object (type weisswurst))))",
       "object-nowhere-to-be-found"},
      {dir.write("bread-only.yaml", bread_at_sink(-M_PI / 2, false)), kCutBread,
       "no-suitable-tool"},
  };
  for (const Impossible& c : cases) {
    const CliResult r = resolve_cli(c.scene, c.designator);
    EXPECT_EQ(r.exit_code, 1) << c.designator;
    EXPECT_NE((r.err + r.out).find(c.failure), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace cutpour
