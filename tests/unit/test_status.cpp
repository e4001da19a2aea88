// status.hpp: the one list of statuses (ROLLKIN_STATUS_LIST) and what is generated from it —
// the enum order, all_statuses, status_name, describe, Error and Checked — and docs/api.md's
// table "Every status and when it arises", which must name every status exactly once.
#include <rollkin/status.hpp>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "support/catch.hpp"

namespace rk = rollkin;

TEST_CASE("status list: all_statuses is in enum order and names and descriptions are distinct",
          "[status]") {
  std::set<std::string> names, descriptions;
  int k = 0;
  for (const rk::Status s : rk::all_statuses) {
    CAPTURE(k);
    CHECK(static_cast<int>(s) == k++);
    names.insert(rk::status_name(s));
    descriptions.insert(rk::describe(s));
  }
  const std::size_t n = sizeof(rk::all_statuses) / sizeof(rk::all_statuses[0]);
  CHECK(names.size() == n);
  CHECK(descriptions.size() == n);
  CHECK(std::string(rk::status_name(rk::Status::ok)) == "ok");
  CHECK(std::string(rk::status_name(rk::Status::not_tangent)) == "not_tangent");
  CHECK(std::string(rk::status_name(rk::Status::non_finite_result)) == "non_finite_result");
  CHECK(names.count("unknown_status") == 0);
}

TEST_CASE("status list: docs/api.md's status table lists every status exactly once", "[status]") {
  std::ifstream f(ROLLKIN_SOURCE_DIR "/docs/api.md");
  REQUIRE(f.good());
  std::multiset<std::string> rows;  // first cell of each row of the table
  std::string line;
  bool in_table = false;
  while (std::getline(f, line)) {
    if (line.rfind("### Every status", 0) == 0) in_table = true;
    else if (in_table && line.rfind("###", 0) == 0) break;
    if (!in_table || line.rfind("| `", 0) != 0) continue;
    const auto end = line.find('`', 3);
    REQUIRE(end != std::string::npos);
    const std::string cell = line.substr(3, end - 3);
    if (cell != "Status") rows.insert(cell);  // not the header row
  }
  for (const rk::Status s : rk::all_statuses) {
    CAPTURE(rk::status_name(s));
    CHECK(rows.count(rk::status_name(s)) == 1);
  }
  CHECK(rows.size() == sizeof(rk::all_statuses) / sizeof(rk::all_statuses[0]));
}
