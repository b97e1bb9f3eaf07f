// The GUI's files include each other in one direction only (issue 13, item
// 3): a module is a file's name without its ending (main_window.h and
// main_window.cpp), a module uses the modules whose headers it includes, and
// no module of app/gui may come back to itself that way (the main window and
// the session manager once included each other).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using Graph = std::map<std::string, std::set<std::string>>;

Graph includeGraph(const std::string& folder) {
  Graph graph;
  const std::regex include("^\\s*#\\s*include\\s+\"" + folder + "/(\\w+)\\.h\"");
  for (const auto& entry : fs::directory_iterator(fs::path(WB_SOURCE_DIR) / folder)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cpp") continue;
    const std::string module = entry.path().stem().string();
    graph[module];
    std::ifstream in(entry.path());
    std::string line;
    std::smatch m;
    while (std::getline(in, line))
      if (std::regex_search(line, m, include) && m[1] != module) graph[module].insert(m[1]);
  }
  return graph;
}

// A cycle as "a -> b -> a", or empty.
std::string findCycle(const Graph& graph) {
  std::map<std::string, int> state;  // 0 new, 1 on the path, 2 done
  std::vector<std::string> path;
  std::string cycle;
  std::function<bool(const std::string&)> visit = [&](const std::string& node) {
    state[node] = 1;
    path.push_back(node);
    const auto it = graph.find(node);
    if (it != graph.end()) {
      for (const std::string& next : it->second) {
        if (state[next] == 1) {
          for (auto p = std::find(path.begin(), path.end(), next); p != path.end(); ++p) cycle += *p + " -> ";
          cycle += next;
          return true;
        }
        if (state[next] == 0 && visit(next)) return true;
      }
    }
    path.pop_back();
    state[node] = 2;
    return false;
  };
  for (const auto& [node, uses] : graph)
    if (state[node] == 0 && visit(node)) return cycle;
  return {};
}

}  // namespace

TEST(IncludeGraph, FindsACycleWhenThereIsOne) {
  const Graph graph = {{"a", {"b"}}, {"b", {"c"}}, {"c", {"a"}}, {"d", {"a"}}};
  EXPECT_EQ(findCycle(graph), "a -> b -> c -> a");
  EXPECT_EQ(findCycle({{"a", {"b"}}, {"b", {}}, {"c", {"a", "b"}}}), "");
}

TEST(IncludeGraph, AppGuiHasNoIncludeCycle) {
  const Graph graph = includeGraph("app/gui");
  ASSERT_TRUE(graph.count("main_window") && graph.count("session")) << "app/gui not found under " << WB_SOURCE_DIR;
  EXPECT_TRUE(graph.at("main_window").count("session"));  // the reader sees the includes
  EXPECT_EQ(findCycle(graph), "");
}
