// Tests rl/src/io/json_io.hpp's integer reader through the JSON readers that use it (the policy's
// JSON form, the demo set's): an integer field written as anything but an integer in range is
// refused by file and field. nlohmann's get<T> had truncated 2.5 (20.5 loaded as obs_dim 20),
// wrapped -1 into 4294967295, read true as 1 and converted 1e300 with undefined behaviour.
#include "policy_fixtures.hpp"
#include "usvrl/demos/demos.hpp"
#include "usvrl/policy/policy_file.hpp"

#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace usv::rl {
namespace {

using namespace test_policy;

// `text` with its first `from` replaced by `to`, which must be there.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// The message `load` throws for `text` written at `path`, or "no error".
template <class Load>
std::string error_of(const std::string& path, const std::string& text, Load load) {
  write_bytes(path, text);
  try {
    load(path);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

class JsonIntegers : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return scratch_.file(name); }
  test::ScratchDir scratch_;
};

TEST_F(JsonIntegers, PolicyObsDimMustBeAnIntegerInTheFormatsRange) {
  const std::string file = path("p.json");
  save_policy(policy_from_model(trained_like_model(20, true, 7), "phase1"), file);
  const std::string text = read_bytes(file);
  const auto load = [](const std::string& p) { load_policy(p, 0); };
  const auto with = [&](const std::string& obs_dim) {
    return error_of(file, replaced(text, "\"obs_dim\":20", "\"obs_dim\":" + obs_dim), load);
  };
  EXPECT_EQ(with("20"), "no error");
  const std::string expected = file + ": obs_dim: expected an integer in [1, 100000], got ";
  EXPECT_EQ(with("1e300"), expected + "1e+300");
  EXPECT_EQ(with("-1"), expected + "-1");
  EXPECT_EQ(with("2.5"), expected + "2.5");
  EXPECT_EQ(with("20.5"), expected + "20.5");  // truncated to 20, it had loaded
  EXPECT_EQ(with("20.0"), expected + "20.0");  // whole, but not as the writer writes it
  EXPECT_EQ(with("true"), expected + "boolean");
  EXPECT_EQ(with("100001"), expected + "100001");
}

TEST_F(JsonIntegers, PolicyIntegerFieldsOutOfTheirTypeAreRefused) {
  const std::string file = path("p.json");
  save_policy(policy_from_model(trained_like_model(20, true, 8), "phase1"), file);
  const std::string text = read_bytes(file);
  const auto load = [](const std::string& p) { load_policy(p, 0); };
  EXPECT_EQ(error_of(file, replaced(text, "\"version\":2", "\"version\":1e300"), load),
            file + ": version: expected an integer in [0, 4294967295], got 1e+300");
  EXPECT_EQ(error_of(file, replaced(text, "\"in\":20", "\"in\":2.5"), load),
            file + ": layers[0].in: expected an integer in [-2147483648, 2147483647], got 2.5");
  EXPECT_EQ(error_of(file, replaced(text, "\"action_dim\":2", "\"action_dim\":-1e300"), load),
            file + ": action_dim: expected an integer in [-2147483648, 2147483647], got -1e+300");
}

TEST_F(JsonIntegers, DemoSetIntegerFieldsMustBeIntegersOfTheirType) {
  DemoSet d;
  d.scenario = "phase1";
  d.obs_dim = 3;
  DemoEpisode e;
  e.seed = 9, e.world = 2, e.episode = 4, e.outcome = DemoOutcome::kSuccess;
  e.observations = {0.1f, 0.2f, 0.3f};
  e.actions = {0.5f, -0.25f};
  e.rewards = {100.0f};
  e.dones = {1};
  d.episodes = {e};
  const std::string file = path("set.json");
  save_demos(d, file);
  const std::string text = read_bytes(file);
  const auto load = [](const std::string& p) { load_demos(p, 0); };
  const auto with = [&](const std::string& from, const std::string& to) {
    return error_of(file, replaced(text, from, to), load);
  };
  EXPECT_EQ(with("\"world\":2", "\"world\":2"), "no error");
  const std::string world =
      file + ": episodes[0].world: expected an integer in [0, 4294967295], got ";
  EXPECT_EQ(with("\"world\":2", "\"world\":1e300"), world + "1e+300");
  EXPECT_EQ(with("\"world\":2", "\"world\":-1"), world + "-1");
  EXPECT_EQ(with("\"world\":2", "\"world\":2.5"), world + "2.5");
  EXPECT_EQ(with("\"world\":2", "\"world\":true"), world + "boolean");
  EXPECT_EQ(with("\"world\":2", "\"world\":4294967296"), world + "4294967296");
  // an integer too long for 64 bits parses as a double
  EXPECT_EQ(with("\"seed\":9", "\"seed\":18446744073709551616"),
            file + ": episodes[0].seed: expected an integer in [0, 18446744073709551615], got " +
                "1.8446744073709552e+19");
  const std::string obs_dim = file + ": obs_dim: expected an integer in [1, 100000], got ";
  EXPECT_EQ(with("\"obs_dim\":3", "\"obs_dim\":1e300"), obs_dim + "1e+300");
  EXPECT_EQ(with("\"obs_dim\":3", "\"obs_dim\":-1"), obs_dim + "-1");
  EXPECT_EQ(with("\"obs_dim\":3", "\"obs_dim\":2.5"), obs_dim + "2.5");
}

}  // namespace
}  // namespace usv::rl
