#pragma once
// TempFolder: the tests' one way to get a temporary folder — fresh and empty, under the system
// temp folder, removed with the object (read-only contents included).

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

namespace motbench::test {

class TempFolder {
 public:
  // Named motbench_<tag>_<suite>_<test>_<process>_<n>: ctest runs tests as parallel processes,
  // and one test may hold several folders of one tag at once.
  explicit TempFolder(const std::string& tag) {
    static std::atomic<int> made{0};
    std::string test = "none";
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
      test = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : test)
      if (c == '/') c = '_';
    dir_ = std::filesystem::temp_directory_path() /
           ("motbench_" + tag + "_" + test + "_" + std::to_string(::getpid()) + "_" +
            std::to_string(made++));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~TempFolder() {
    std::error_code ec;  // a test may have made its folder unreadable
    std::filesystem::permissions(dir_, std::filesystem::perms::owner_all, ec);
    std::filesystem::remove_all(dir_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::filesystem::path& path() const { return dir_; }
  operator const std::filesystem::path&() const { return dir_; }
  std::filesystem::path operator/(const std::string& name) const { return dir_ / name; }
  std::string string() const { return dir_.string(); }

  // The path of `name` inside the folder.
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  // Writes `content` to `name` inside the folder; returns its path.
  std::string write(const std::string& name, const std::string& content) const {
    const std::string p = file(name);
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace motbench::test
