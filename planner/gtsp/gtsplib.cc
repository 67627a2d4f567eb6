#include "planner/gtsp/gtsplib.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/gtsp/tsplib_distance.h"

namespace manitour::gtsp {
namespace {

constexpr double kMaxCoordinate = 1e15;

std::string Trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// Whitespace tokens with their 1-based line numbers; header lines are read whole.
class Lexer {
 public:
  Lexer(const std::string& text, std::string file) : file_(std::move(file)) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) lines_.push_back(line);
  }
  const std::string& file() const { return file_; }
  int line() const { return static_cast<int>(row_) + 1; }

  // Skips whitespace (across lines); false at the end of the text.
  bool SkipSpace() {
    while (row_ < lines_.size()) {
      const std::string& l = lines_[row_];
      while (col_ < l.size() && std::isspace(static_cast<unsigned char>(l[col_]))) ++col_;
      if (col_ < l.size()) return true;
      ++row_;
      col_ = 0;
    }
    return false;
  }
  bool AtLineStart() const {
    const std::string& l = lines_[row_];
    for (std::size_t i = 0; i < col_; ++i) {
      if (!std::isspace(static_cast<unsigned char>(l[i]))) return false;
    }
    return true;
  }
  std::string PeekToken() {
    if (!SkipSpace()) return "";
    const std::string& l = lines_[row_];
    std::size_t e = col_;
    while (e < l.size() && !std::isspace(static_cast<unsigned char>(l[e]))) ++e;
    return l.substr(col_, e - col_);
  }
  std::string NextToken(const std::string& what) {
    std::string t = PeekToken();
    if (t.empty()) Fail("expected " + what + ", found the end of the file");
    col_ += t.size();
    return t;
  }
  // The rest of the current line from the cursor; moves to the next line.
  std::string RestOfLine() {
    std::string r = lines_[row_].substr(col_);
    ++row_;
    col_ = 0;
    return r;
  }
  double NextNumber(const std::string& what) {
    const int at = (SkipSpace(), line());
    const std::string t = NextToken(what);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || errno != 0 || !std::isfinite(v)) {
      FailAt(at, "expected " + what + ", found '" + t + "'");
    }
    return v;
  }
  long long NextInt(const std::string& what) {
    const int at = (SkipSpace(), line());
    const std::string t = NextToken(what);
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (end != t.c_str() + t.size() || errno != 0) {
      FailAt(at, "expected " + what + ", found '" + t + "'");
    }
    return v;
  }
  [[noreturn]] void Fail(const std::string& msg) const { FailAt(line(), msg); }
  [[noreturn]] void FailAt(int at, const std::string& msg) const {
    throw InputError(AtLine(file_, at, msg));
  }

 private:
  std::string file_;
  std::vector<std::string> lines_;
  std::size_t row_ = 0, col_ = 0;
};

long long ParseHeaderInt(const Lexer& lex, int at, const std::string& key, const std::string& v) {
  char* end = nullptr;
  const long long x = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || end != v.c_str() + v.size() || x < 1) {
    lex.FailAt(at, "expected a positive integer for " + key + ", found '" + v + "'");
  }
  return x;
}

// Explicit weights: which (i, j) the k-th number of each format fills.
void ReadExplicit(Lexer& lex, const std::string& format, int n, std::size_t text_size,
                  int section_line, std::vector<double>& w) {
  // Each weight takes at least two bytes (a digit and a separator): a matrix the file cannot hold
  // is refused before its n² doubles are allocated.
  const auto nn = static_cast<unsigned long long>(n);
  const unsigned long long needed = format == "FULL_MATRIX"                    ? nn * nn
                                    : format.find("DIAG") != std::string::npos ? nn * (nn + 1) / 2
                                                                               : nn * (nn - 1) / 2;
  if (needed > text_size / 2 + 1) {
    lex.FailAt(section_line, "EDGE_WEIGHT_SECTION of DIMENSION " + std::to_string(n) + " needs " +
                                 std::to_string(needed) + " weights, more than the file's " +
                                 std::to_string(text_size) + " bytes can hold");
  }
  w.assign(static_cast<std::size_t>(n) * n, 0.0);
  auto put = [&](int i, int j, bool mirror) {
    const double v =
        lex.NextNumber("an edge weight (" + format + ", row " + std::to_string(i + 1) + ")");
    w[static_cast<std::size_t>(i) * n + j] = v;
    if (mirror) w[static_cast<std::size_t>(j) * n + i] = v;
  };
  if (format == "FULL_MATRIX") {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) put(i, j, false);
  } else if (format == "UPPER_ROW" || format == "LOWER_COL") {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) put(i, j, true);
  } else if (format == "LOWER_ROW" || format == "UPPER_COL") {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) put(i, j, true);
  } else if (format == "UPPER_DIAG_ROW" || format == "LOWER_DIAG_COL") {
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j) put(i, j, true);
  } else if (format == "LOWER_DIAG_ROW" || format == "UPPER_DIAG_COL") {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) put(i, j, true);
  } else {
    lex.Fail("unsupported EDGE_WEIGHT_FORMAT '" + format +
             "' (expected FULL_MATRIX, UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW, LOWER_DIAG_ROW or a "
             "*_COL form)");
  }
}

}  // namespace

Instance ParseGtspLib(const std::string& text, const std::string& file,
                      const GtspLibOptions& options) {
  Lexer lex(text, file);
  std::string name, type, weight_type_name, weight_format;
  long long n = 0, m = 0;
  int weight_type_line = 0;
  std::vector<CoordNode> nodes;
  std::vector<double> weights;
  std::vector<int> cluster_of;
  bool have_coords = false, have_weights = false, have_sets = false;

  while (lex.SkipSpace()) {
    const int at = lex.line();
    std::string token = lex.PeekToken();
    std::string keyword = Upper(token);
    if (!keyword.empty() && keyword.back() == ':') keyword.pop_back();
    if (keyword == "EOF") break;
    if (keyword == "NODE_COORD_SECTION" || keyword == "EDGE_WEIGHT_SECTION" ||
        keyword == "GTSP_SET_SECTION" || keyword == "DISPLAY_DATA_SECTION") {
      lex.NextToken("a section name");
      if (lex.PeekToken() == ":") lex.NextToken(":");
      if (n == 0) lex.FailAt(at, "expected DIMENSION before " + keyword);
      if (keyword == "NODE_COORD_SECTION" || keyword == "DISPLAY_DATA_SECTION") {
        std::vector<CoordNode>& into = nodes;
        std::vector<CoordNode> ignored;
        std::vector<CoordNode>& dst = keyword == "NODE_COORD_SECTION" ? into : ignored;
        dst.assign(n, CoordNode{});
        std::vector<bool> seen(n, false);
        for (long long k = 0; k < n; ++k) {
          const int id_line = (lex.SkipSpace(), lex.line());
          const long long id = lex.NextInt("a node id");
          if (id < 1 || id > n || seen[id - 1]) {
            lex.FailAt(id_line, "expected a new node id in [1, " + std::to_string(n) + "], found " +
                                    std::to_string(id));
          }
          seen[id - 1] = true;
          dst[id - 1].x = lex.NextNumber("the x coordinate of node " + std::to_string(id));
          dst[id - 1].y = lex.NextNumber("the y coordinate of node " + std::to_string(id));
          // TSPLIB rounds distances to integers: beyond ±1e15 they would not fit one.
          if (!(std::abs(dst[id - 1].x) <= kMaxCoordinate &&
                std::abs(dst[id - 1].y) <= kMaxCoordinate)) {
            lex.FailAt(id_line, "expected coordinates of node " + std::to_string(id) +
                                    " within ±1e15, found a larger one");
          }
        }
        if (keyword == "NODE_COORD_SECTION") have_coords = true;
      } else if (keyword == "EDGE_WEIGHT_SECTION") {
        if (weight_format.empty())
          lex.FailAt(at, "expected EDGE_WEIGHT_FORMAT before EDGE_WEIGHT_SECTION");
        ReadExplicit(lex, weight_format, static_cast<int>(n), text.size(), at, weights);
        have_weights = true;
      } else {
        if (m == 0) lex.FailAt(at, "expected GTSP_SETS before GTSP_SET_SECTION");
        cluster_of.assign(n, -1);
        std::vector<bool> set_seen(m, false);
        for (long long s = 0; s < m; ++s) {
          const int set_line = (lex.SkipSpace(), lex.line());
          const long long id = lex.NextInt("a set id");
          if (id < 1 || id > m || set_seen[id - 1]) {
            lex.FailAt(set_line, "expected a new set id in [1, " + std::to_string(m) + "], found " +
                                     std::to_string(id));
          }
          set_seen[id - 1] = true;
          int count = 0;
          for (;;) {
            const int v_line = (lex.SkipSpace(), lex.line());
            const long long v = lex.NextInt("a vertex id or -1 ending set " + std::to_string(id));
            if (v == -1) break;
            if (v < 1 || v > n) {
              lex.FailAt(v_line, "expected a vertex id in [1, " + std::to_string(n) + "] in set " +
                                     std::to_string(id) + ", found " + std::to_string(v));
            }
            if (cluster_of[v - 1] >= 0) {
              lex.FailAt(v_line, "vertex " + std::to_string(v) + " is in set " +
                                     std::to_string(cluster_of[v - 1] + 1) + " and again in set " +
                                     std::to_string(id));
            }
            cluster_of[v - 1] = static_cast<int>(id - 1);
            ++count;
          }
          if (count == 0) lex.FailAt(set_line, "set " + std::to_string(id) + " is empty");
        }
        for (long long v = 0; v < n; ++v) {
          if (cluster_of[v] < 0) {
            lex.Fail("vertex " + std::to_string(v + 1) + " is in no set of GTSP_SET_SECTION");
          }
        }
        have_sets = true;
      }
      continue;
    }
    // A header line "KEY : VALUE".
    if (!lex.AtLineStart()) lex.FailAt(at, "expected a new line, found '" + token + "'");
    const std::string line = lex.RestOfLine();
    std::size_t colon = line.find(':');
    std::string key, value;
    if (colon != std::string::npos) {
      key = Upper(Trim(line.substr(0, colon)));
      value = Trim(line.substr(colon + 1));
    } else {
      // A few GTSP-LIB files omit the colon ("TYPE  AGTSP"): accept it for the known keys.
      key = Upper(token);
      value = Trim(Trim(line).substr(token.size()));
      static const char* const kKeys[] = {"NAME",
                                          "TYPE",
                                          "COMMENT",
                                          "DIMENSION",
                                          "GTSP_SETS",
                                          "EDGE_WEIGHT_TYPE",
                                          "EDGE_WEIGHT_FORMAT"};
      if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
        lex.FailAt(at, "expected 'KEY : VALUE' or a section name, found '" + Trim(line) + "'");
      }
    }
    if (key == "NAME") {
      name = value;
    } else if (key == "COMMENT" || key == "NODE_COORD_TYPE" || key == "DISPLAY_DATA_TYPE") {
    } else if (key == "TYPE") {
      type = Upper(value.substr(0, value.find_first_of(" \t(")));
      if (type != "TSP" && type != "ATSP" && type != "GTSP" && type != "AGTSP") {
        lex.FailAt(at, "expected TYPE GTSP, AGTSP, TSP or ATSP, found '" + value + "'");
      }
    } else if (key == "DIMENSION") {
      n = ParseHeaderInt(lex, at, key, value);
      if (n > 100000000) lex.FailAt(at, "DIMENSION " + value + " is too large");
      // Every vertex appears at least once (a coordinate line, a weight, a set entry), in at least
      // two bytes: refuse a count the file cannot hold before allocating for it.
      if (static_cast<unsigned long long>(n) > text.size() / 2) {
        lex.FailAt(at, "DIMENSION " + value + " is more vertices than the file's " +
                           std::to_string(text.size()) + " bytes can hold");
      }
    } else if (key == "GTSP_SETS") {
      m = ParseHeaderInt(lex, at, key, value);
      if (static_cast<unsigned long long>(m) > text.size() / 2) {
        lex.FailAt(at, "GTSP_SETS " + value + " is more sets than the file's " +
                           std::to_string(text.size()) + " bytes can hold");
      }
    } else if (key == "EDGE_WEIGHT_TYPE") {
      EdgeWeightType t;
      if (!ParseEdgeWeightType(Upper(value), t)) {
        lex.FailAt(at, "unsupported EDGE_WEIGHT_TYPE '" + value +
                           "' (expected EUC_2D, CEIL_2D, ATT, GEO, GEOM or EXPLICIT)");
      }
      weight_type_name = Upper(value);
      weight_type_line = at;
    } else if (key == "EDGE_WEIGHT_FORMAT") {
      weight_format = Upper(value);
    } else {
      lex.FailAt(at, "unknown header key '" + key + "'");
    }
  }

  const int end_line = lex.line();
  if (n == 0) lex.FailAt(end_line, "expected a DIMENSION, found none");
  if (weight_type_name.empty()) lex.FailAt(end_line, "expected an EDGE_WEIGHT_TYPE, found none");
  if (!have_sets) {
    if (m != 0) lex.FailAt(end_line, "expected a GTSP_SET_SECTION, found none");
    // A plain TSP: every vertex is its own cluster.
    cluster_of.resize(n);
    for (long long v = 0; v < n; ++v) cluster_of[v] = static_cast<int>(v);
  }
  EdgeWeightType wt;
  ParseEdgeWeightType(weight_type_name, wt);
  Instance result = [&]() -> Instance {
    if (wt == EdgeWeightType::kExplicit) {
      if (!have_weights) {
        lex.FailAt(weight_type_line, "EDGE_WEIGHT_TYPE EXPLICIT needs an EDGE_WEIGHT_SECTION");
      }
      return Instance::Dense(static_cast<int>(n), std::move(cluster_of), std::move(weights));
    }
    if (!have_coords) {
      lex.FailAt(weight_type_line,
                 "EDGE_WEIGHT_TYPE " + weight_type_name + " needs a NODE_COORD_SECTION");
    }
    for (CoordNode& node : nodes) PrepareNode(wt, node);
    std::vector<double> xy;
    xy.reserve(2 * nodes.size());
    for (const CoordNode& node : nodes) {
      const bool sphere = wt == EdgeWeightType::kGeo || wt == EdgeWeightType::kGeom;
      xy.push_back(sphere ? node.lon * std::cos(node.lat) : node.x);
      xy.push_back(sphere ? node.lat : node.y);
    }
    if (n <= options.max_dense_vertices) {
      std::vector<double> w(static_cast<std::size_t>(n) * n, 0.0);
      for (long long i = 0; i < n; ++i) {
        for (long long j = 0; j < i; ++j) {
          const double d = TsplibDistance(wt, nodes[i], nodes[j]);
          w[i * n + j] = d;
          w[j * n + i] = d;
        }
      }
      Instance dense = Instance::Dense(static_cast<int>(n), std::move(cluster_of), std::move(w));
      dense.SetPoints(std::move(xy));
      return dense;
    }
    auto shared = std::make_shared<const std::vector<CoordNode>>(std::move(nodes));
    Instance oracle = Instance::FromCallback(
        static_cast<int>(n), std::move(cluster_of),
        [shared, wt](int u, int v) { return TsplibDistance(wt, (*shared)[u], (*shared)[v]); },
        /*symmetric=*/true);
    oracle.SetPoints(std::move(xy));
    return oracle;
  }();
  result.name = name;
  return result;
}

Instance ReadGtspLib(const std::string& path, const GtspLibOptions& options) {
  return ParseGtspLib(ReadFile(path), path, options);
}

std::string FormatGtspLib(const Instance& instance, const std::string& name) {
  const int n = instance.num_vertices();
  if (n > 20000) {
    throw InputError("GTSP-LIB output of '" + name + "': " + std::to_string(n) +
                     " vertices is too many for an explicit matrix (at most 20000)");
  }
  std::ostringstream out;
  out << "NAME : " << name << "\nTYPE : " << (instance.symmetric() ? "GTSP" : "AGTSP")
      << "\nCOMMENT : written by manitour\nDIMENSION : " << n
      << "\nGTSP_SETS : " << instance.num_clusters()
      << "\nEDGE_WEIGHT_TYPE : EXPLICIT\nEDGE_WEIGHT_FORMAT : FULL_MATRIX\nEDGE_WEIGHT_SECTION\n";
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) {
      const double c = instance.Cost(u, v);
      if (c != std::round(c) || std::fabs(c) > 9e15) {
        throw InputError("GTSP-LIB output of '" + name + "': cost " + std::to_string(u + 1) +
                         " -> " + std::to_string(v + 1) + " is " + std::to_string(c) +
                         ", expected an integer");
      }
      out << (v ? " " : "") << static_cast<long long>(c);
    }
    out << "\n";
  }
  out << "GTSP_SET_SECTION\n";
  for (int c = 0; c < instance.num_clusters(); ++c) {
    out << c + 1;
    for (int v : instance.cluster(c)) out << " " << v + 1;
    out << " -1\n";
  }
  out << "EOF\n";
  return out.str();
}

void WriteGtspLib(const Instance& instance, const std::string& name, const std::string& path) {
  WriteFileAtomic(path, FormatGtspLib(instance, name));
}

Tour ReadTourFile(const std::string& path) {
  Lexer lex(ReadFile(path), path);
  Tour tour;
  bool in_section = false;
  bool any_section = false;
  while (lex.SkipSpace()) {
    const int at = lex.line();
    std::string token = lex.PeekToken();
    const std::string up = Upper(token);
    if (up == "EOF") break;
    if (up == "TOUR_SECTION") {
      lex.NextToken("TOUR_SECTION");
      in_section = any_section = true;
      continue;
    }
    const bool numeric = std::isdigit(static_cast<unsigned char>(token[0])) || token[0] == '-';
    if (!numeric && !in_section && lex.AtLineStart() && tour.empty()) {
      lex.RestOfLine();  // a header line (NAME : …) of a TSPLIB tour file
      continue;
    }
    const long long v = lex.NextInt("a 1-based vertex id");
    if (v == -1 && (in_section || any_section)) break;
    if (v < 1 || v > 2000000000) lex.FailAt(at, "expected a 1-based vertex id, found " + token);
    tour.push_back(static_cast<int>(v - 1));
  }
  if (tour.empty()) throw InputError(AtLine(path, 0, "expected a tour, found no vertex id"));
  return tour;
}

}  // namespace manitour::gtsp
