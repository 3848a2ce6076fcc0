// texmap batch: many jobs in one process, each exactly as its own command line would run it, paths checked across
// jobs before any work, failures isolated and reported one line per job.
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

std::vector<nlohmann::json> lines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(nlohmann::json::parse(l));
  return out;
}

TEST(CliBatch, JobsRunAsAloneFailuresStayAloneAndCollisionsAreRefusedFirst) {
  test::TempDir d;
  auto job = [&](const std::string& cmd, const std::vector<std::string>& args) {
    nlohmann::json j = {{"command", cmd}, {"args", args}};
    return j.dump() + "\n";
  };
  const std::string manifest =
      job("project", {kData + "/sphere.obj", "-o", d.file("a.obj"), "--onto", "sphere", "--max-uv-error", "0.01"}) +
      job("displace", {kData + "/sphere.obj", "--onto", "sphere", "--map", d.file("missing.png"), "-o", d.file("b.obj")}) +
      job("project", {kData + "/torus.off", "-o", d.file("a.obj"), "--onto", "cylinder"}) +  // a.obj again
      "{broken\n" +
      job("patch", {kData + "/creased_cube.obj", "-o", d.file("c.obj"), "--rate", "3"}) +
      job("info", {d.file("a.obj")});  // reads what job 1 wrote: a chain, in order
  test::write_text(d.file("jobs.jsonl"), manifest);
  const auto r = test::run(TEXMAP_BINARY, "batch --manifest " + d.file("jobs.jsonl") + " --results " + d.file("r.jsonl"));
  EXPECT_EQ(r.exit_code, 1) << r.err;  // some failed
  const auto res = lines(test::read_text(d.file("r.jsonl")));
  ASSERT_EQ(res.size(), 6u);
  const int expected[] = {0, 1, 2, 2, 0, 0};
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(res[i]["job"], i + 1);
    EXPECT_EQ(res[i]["exit_code"], expected[i]) << res[i].dump();
  }
  EXPECT_NE(res[1]["message"].get<std::string>().find("missing.png"), std::string::npos);
  EXPECT_NE(res[2]["message"].get<std::string>().find("job 1 writes it too"), std::string::npos) << res[2].dump();
  EXPECT_EQ(res[3]["line"], 4);
  EXPECT_FALSE(test::file_exists(d.file("b.obj")));
  // Each output is the file its own command line makes.
  ASSERT_EQ(test::run(TEXMAP_BINARY, "project " + kData + "/sphere.obj -o " + d.file("a1.obj") + " --onto sphere --max-uv-error 0.01").exit_code, 0);
  ASSERT_EQ(test::run(TEXMAP_BINARY, "patch " + kData + "/creased_cube.obj -o " + d.file("c1.obj") + " --rate 3").exit_code, 0);
  EXPECT_TRUE(test::read_text(d.file("a.obj")) == test::read_text(d.file("a1.obj")));  // the sphere, not the torus
  EXPECT_TRUE(test::read_text(d.file("c.obj")) == test::read_text(d.file("c1.obj")));
}

TEST(CliBatch, CsvManifestsWithJobsSideBySide) {
  test::TempDir d;
  std::string csv = "input,output,options\n";
  for (int i = 0; i < 6; ++i)
    csv += kData + "/torus.off," + d.file("t" + std::to_string(i) + ".obj") + ",\"--onto sphere --max-uv-error 0.00" +
           std::to_string(i + 2) + "\"\n";
  test::write_text(d.file("jobs.csv"), csv);
  const auto r = test::run(TEXMAP_BINARY, "--threads 2 batch --manifest " + d.file("jobs.csv") + " --command project --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto res = lines(r.out);  // results on stdout, in manifest order
  ASSERT_EQ(res.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(res[i]["job"], i + 1);
    EXPECT_EQ(res[i]["exit_code"], 0);
    const std::string alone = d.file("alone" + std::to_string(i) + ".obj");
    ASSERT_EQ(test::run(TEXMAP_BINARY, "project " + kData + "/torus.off -o " + alone + " --onto sphere --max-uv-error 0.00" +
                                           std::to_string(i + 2)).exit_code, 0);
    EXPECT_TRUE(test::read_text(alone) == test::read_text(d.file("t" + std::to_string(i) + ".obj"))) << i;
  }
  // No command for a CSV without a command column: every job fails, named.
  const auto bad = test::run(TEXMAP_BINARY, "batch --manifest " + d.file("jobs.csv"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.out.find("no command"), std::string::npos) << bad.out;
}

TEST(CliBatch, TheBatchsOwnFilesAreCheckedAgainstTheJobs) {
  test::TempDir d;
  test::write_text(d.file("in.obj"), test::read_text(kData + "/cube.obj"));
  const std::string in_before = test::read_text(d.file("in.obj"));
  auto job = [&](const std::string& out) {
    return nlohmann::json{{"command", "project"}, {"args", {d.file("in.obj"), "-o", out, "--onto", "box"}}}.dump() + "\n";
  };
  // A job writing the results file or the manifest fails alone (exit 2), before any work; the other runs. (Both named
  // .obj here, so that the jobs' own checks of the output format pass and the batch's check is the one that refuses.)
  test::write_text(d.file("jobs.obj"), job(d.file("r.obj")) + job(d.file("jobs.obj")) + job(d.file("ok.obj")));
  const std::string manifest = test::read_text(d.file("jobs.obj"));
  auto r = test::run(TEXMAP_BINARY, "batch --manifest " + d.file("jobs.obj") + " --results " + d.file("r.obj"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto res = lines(test::read_text(d.file("r.obj")));
  ASSERT_EQ(res.size(), 3u);
  EXPECT_EQ(res[0]["exit_code"], 2);
  EXPECT_NE(res[0]["message"].get<std::string>().find("the batch's --results file"), std::string::npos) << res[0].dump();
  EXPECT_EQ(res[1]["exit_code"], 2);
  EXPECT_NE(res[1]["message"].get<std::string>().find("the batch's manifest"), std::string::npos) << res[1].dump();
  EXPECT_EQ(res[2]["exit_code"], 0);
  EXPECT_TRUE(test::read_text(d.file("jobs.obj")) == manifest);
  // Results that would replace a job's input: the whole batch is refused and nothing is touched.
  r = test::run(TEXMAP_BINARY, "batch --manifest " + d.file("jobs.obj") + " --results " + d.file("in.obj"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is an input of job 1"), std::string::npos) << r.err;
  EXPECT_TRUE(test::read_text(d.file("in.obj")) == in_before);
}

}  // namespace
}  // namespace texmap
