/// parse_command_template and instantiate: the shell-like splitting rules of
/// command_template.hpp.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <isopeel/audit/command_template.hpp>
#include <isopeel/core/errors.hpp>

namespace audit = isopeel::audit;

TEST(AuditCommandTemplate, SplitsLikeAShellAndSubstitutesInsideWords) {
  const auto t =
      audit::parse_command_template(R"(my\ tool -x 'a b' "c \"d\"" --in={in} {out}.ply)");
  EXPECT_EQ(t.words, (std::vector<std::string>{"my tool", "-x", "a b", "c \"d\"", "--in={in}",
                                               "{out}.ply"}));
  EXPECT_EQ(t.output_extension, ".ply");
  const auto argv = audit::instantiate(t, "/w d/points.xyz", "/w d/mesh.ply");
  EXPECT_EQ(argv[4], "--in=/w d/points.xyz");
  EXPECT_EQ(argv[5], "/w d/mesh.ply");
  // Default extension, and a path containing a placeholder's text is not substituted again.
  const auto u = audit::parse_command_template("tool {in} {out}");
  EXPECT_EQ(u.output_extension, ".off");
  EXPECT_EQ(audit::instantiate(u, "/{out}/p.xyz", "/m.off"),
            (std::vector<std::string>{"tool", "/{out}/p.xyz", "/m.off"}));
  // Shell metacharacters are ordinary characters.
  EXPECT_EQ(audit::parse_command_template("a;b {in} {out} | c").words,
            (std::vector<std::string>{"a;b", "{in}", "{out}", "|", "c"}));
  EXPECT_THROW((void)audit::parse_command_template("tool {in}"), isopeel::InputError);
  EXPECT_THROW((void)audit::parse_command_template("tool '{in} {out}"), isopeel::InputError);
  EXPECT_THROW((void)audit::parse_command_template("tool {in} {out}\\"), isopeel::InputError);
}
