#include "planner/surface/mesh_header.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/common/text.h"

namespace manitour::surface {

namespace {

constexpr size_t kHeadBytes = 1 << 16;

bool StartsWithWord(const std::string& text, const std::string& word) {
  return text.size() >= word.size() && text.compare(0, word.size(), word) == 0 &&
         (text.size() == word.size() ||
          std::isspace(static_cast<unsigned char>(text[word.size()])));
}

// A non-negative decimal count, or false.
bool ParseCount(const std::string& token, unsigned long long* value) {
  if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  *value = std::strtoull(token.c_str(), nullptr, 10);
  return errno != ERANGE;
}

[[noreturn]] void TooMany(const std::string& name, const std::string& what,
                          unsigned long long count, size_t file_size) {
  throw InputError(name + ": header declares " + std::to_string(count) + " " + what +
                   ", more than the file's " + std::to_string(file_size) + " bytes can hold");
}

// assimp's PLY reader takes a .ply file whose first three letters are "ply" in any case
// ("PLY\r", "plyJfo…"), and never returns on such a header without its end_header (mesh_fuzz).
bool IsPlyByName(const std::string& head, const std::string& name) {
  return ToLower(std::filesystem::path(name).extension().string()) == ".ply" &&
         ToLower(head.substr(0, 3)) == "ply";
}

void CheckPly(const std::string& head, size_t file_size, const std::string& name) {
  std::istringstream in(head);
  std::string line;
  std::getline(in, line);  // "ply"
  unsigned long long total = 0;
  bool ended = false;
  bool ascii = false;
  std::set<std::string> declared;
  // The elements in order: name, count, and whether the first property is a list (faces).
  struct Element {
    std::string name;
    unsigned long long count = 0;
    bool list_first = false;
    bool has_property = false;
  };
  std::vector<Element> elements;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword, element, count_text;
    words >> keyword;
    if (keyword == "end_header") {
      ended = true;
      break;
    }
    if (keyword == "format") {
      std::string format;
      words >> format;
      ascii = format == "ascii";
    }
    if (keyword == "property" && !elements.empty() && !elements.back().has_property) {
      std::string type;
      words >> type;
      elements.back().list_first = type == "list";
      elements.back().has_property = true;
    }
    if (keyword != "element") continue;
    words >> element >> count_text;
    // assimp merges a second element of the same name into the first and then fails an
    // assertion in its triangulation (abort; mesh fuzz finding).
    if (!declared.insert(element).second) {
      throw InputError(name + ": PLY header: element '" + element + "' declared twice");
    }
    unsigned long long count = 0;
    if (!ParseCount(count_text, &count)) {
      throw InputError(name + ": PLY header: expected a count after 'element " + element +
                       "', found '" + count_text + "'");
    }
    // Every entry takes at least one byte, in ASCII and in binary.
    if (count > file_size || total + count > file_size)
      TooMany(name, "'" + element + "' entries", count, file_size);
    if (element == "face") CheckTriangleCount(count, name);
    total += count;
    elements.push_back({element, count});
  }
  // An ASCII body, one entry per line: a face with fewer than three indices makes assimp fail an
  // assertion in its triangulation (abort; mesh fuzz finding, e.g. a body with more vertex lines
  // than the header declares). Checked as far as the bytes given reach.
  if (ended && ascii) {
    for (const Element& e : elements) {
      for (unsigned long long i = 0; i < e.count && std::getline(in, line); ++i) {
        if (!e.list_first) continue;
        std::istringstream words(line);
        long long n = -1;
        words >> n;
        if (n < 3) {
          throw InputError(name + ": PLY '" + e.name + "' entry " + std::to_string(i) +
                           ": expected a list of at least 3 indices, found '" + line + "'");
        }
      }
    }
  }
  // Without it assimp's PLY reader never returns (fuzz finding).
  if (!ended && head.size() >= kHeadBytes) {
    throw InputError(name + ": PLY header: no 'end_header' in the first " +
                     std::to_string(kHeadBytes) + " bytes");
  }
  if (!ended) throw InputError(name + ": PLY header: no 'end_header' line (truncated header?)");
}

void CheckOff(const std::string& head, size_t file_size, const std::string& name) {
  // "OFF" (or COFF, NOFF, nOFF with its dimension, …) then "vertices faces edges", comments
  // starting with '#'. assimp reads the counts right after the letters "OFF", so "OFF99999999999"
  // declares 99,999,999,999 vertices (mesh_fuzz).
  std::istringstream in(head);
  std::string line;
  std::vector<std::string> tokens;
  bool keyword = true;
  int skip = 0;  // nOFF's dimension
  while (tokens.size() < 2 && std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string w;
    while (words >> w) {
      if (keyword) {
        keyword = false;
        const size_t off = w.find("OFF");
        // A .off file without the keyword: assimp reads the counts from its first word on (fuzz
        // finding: "6666666661 …" asked for 28 GB).
        if (off != std::string::npos) {
          skip = w.substr(0, off).find('n') != std::string::npos ? 1 : 0;
          w = w.substr(off + 3);
          if (w.empty()) continue;
        }
      }
      if (skip > 0) {
        --skip;
        continue;
      }
      tokens.push_back(w);
    }
  }
  unsigned long long total = 0;
  for (size_t i = 0; i < tokens.size() && i < 2; ++i) {
    unsigned long long count = 0;
    // assimp reads the leading digits of a token as the count (and wraps it to 32 bits), so a
    // token such as "0666666666661`" would become 946,735,781 faces: refuse it here (mesh_fuzz).
    if (!ParseCount(tokens[i], &count)) {
      throw InputError(name + ": OFF header: expected the number of " +
                       (i == 0 ? "vertices" : "faces") + ", found '" + tokens[i] + "'");
    }
    if (count > file_size || total + count > file_size) {
      TooMany(name, i == 0 ? "vertices" : "faces", count, file_size);
    }
    if (i == 1) CheckTriangleCount(count, name);
    total += count;
  }
}

// The 1-based line of byte `at` of `text`.
int LineAt(const std::string& text, size_t at) {
  return 1 + static_cast<int>(
                 std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

bool IsColladaByName(const std::string& head, const std::string& name) {
  return ToLower(std::filesystem::path(name).extension().string()) == ".dae" ||
         head.find("<COLLADA") != std::string::npos;
}

// assimp 5.2.4's COLLADA reader crashes (a null pointer) on a data array whose count attribute is
// missing, empty, zero or negative, and reserves whatever count it is given (mesh fuzz findings).
void CheckCollada(const std::string& text, size_t file_size, const std::string& name) {
  static const char* const kArrays[] = {"<float_array", "<int_array",   "<bool_array",
                                        "<Name_array",  "<IDREF_array", "<SIDREF_array",
                                        "<token_array"};
  for (const char* tag : kArrays) {
    const size_t tag_size = std::strlen(tag);
    for (size_t at = text.find(tag); at != std::string::npos; at = text.find(tag, at + 1)) {
      const size_t end = text.find('>', at);
      const std::string element = text.substr(at, end == std::string::npos ? 256 : end - at);
      const auto where = [&] {  // only for an error: counting lines per array is O(file)
        return name + ":" + std::to_string(LineAt(text, at)) + ": COLLADA <" + (tag + 1) + ">";
      };
      const size_t count_at = element.find(" count=\"", tag_size);
      if (count_at == std::string::npos) {
        throw InputError(where() + " has no count attribute (expected count=\"N\", N > 0)");
      }
      const size_t value_at = count_at + 8;
      const std::string value = element.substr(value_at, element.find('"', value_at) - value_at);
      unsigned long long count = 0;
      if (!ParseCount(value, &count) || count == 0) {
        throw InputError(where() + ": expected count=\"N\" with N > 0, found count=\"" + value +
                         "\"");
      }
      if (count > file_size)
        TooMany(name, std::string("<") + (tag + 1) + "> values", count, file_size);
    }
  }
  // Index lists: assimp reads a stray character inside one as a huge index and allocates for it
  // (mesh fuzz finding: "0 3`2 1" in a <p> took gigabytes).
  for (const char* tag : {"<p>", "<v>", "<vcount>", "<h>"}) {
    for (size_t at = text.find(tag); at != std::string::npos; at = text.find(tag, at + 1)) {
      const size_t begin = at + std::strlen(tag);
      const size_t end = std::min(text.find('<', begin), text.size());
      const size_t bad = text.find_first_not_of("0123456789 \t\r\n", begin);
      if (bad < end) {
        throw InputError(name + ":" + std::to_string(LineAt(text, at)) + ": COLLADA " + tag +
                         " holds a character that is no digit or space (expected indices)");
      }
    }
  }
}

}  // namespace

size_t MaxMeshTriangles() {
  const size_t n = PositiveFromEnvironment("MANITOUR_MAX_TRIANGLES");
  return n > 0 ? n : kDefaultMaxMeshTriangles;
}

void CheckTriangleCount(unsigned long long triangles, const std::string& name) {
  if (triangles <= MaxMeshTriangles()) return;
  throw InputError(name + ": " + std::to_string(triangles) + " triangles, more than the " +
                   std::to_string(MaxMeshTriangles()) +
                   " a mesh may have (simplify it, or set MANITOUR_MAX_TRIANGLES to raise the "
                   "limit)");
}

void CheckMeshHeader(const std::string& head, size_t file_size, const std::string& name) {
  // A binary STL: its triangle count at bytes 80..83 and exactly the size it implies.
  if (head.size() >= 84 && file_size >= 84) {
    uint32_t count = 0;
    std::memcpy(&count, head.data() + 80, sizeof count);  // little-endian, as x86-64
    if (84 + 50ull * count == file_size) CheckTriangleCount(count, name);
  }
  // A text mesh (an ASCII PLY, even one whose magic word is damaged) holds no NUL byte: assimp's
  // PLY reader crashes on one in the vertex data (found by the mesh fuzz target).
  const size_t ascii = head.find("format ascii");
  if (ascii != std::string::npos && head.find('\0') != std::string::npos &&
      head.find("ply") < ascii) {
    throw InputError(name + ": ASCII PLY contains a NUL byte (a binary or damaged file?)");
  }
  if (IsColladaByName(head, name)) CheckCollada(head, file_size, name);
  if (StartsWithWord(head, "ply") || IsPlyByName(head, name)) {
    CheckPly(head, file_size, name);
    return;
  }
  const bool off_name = ToLower(std::filesystem::path(name).extension().string()) == ".off";
  for (const char* off : {"OFF", "COFF", "NOFF", "CNOFF", "STOFF", "4OFF", "nOFF"}) {
    if (off_name || head.compare(0, std::strlen(off), off) == 0) {
      CheckOff(head, file_size, name);
      return;
    }
  }
}

void CheckMeshFile(const std::filesystem::path& path) {
  const std::string name = path.string();
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw InputError(name + ": cannot open mesh file: " + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) throw InputError(name + ": is a folder, expected a mesh file");
  if (!S_ISREG(st.st_mode))
    throw InputError(name + ": is not a regular file, expected a mesh file");
  const size_t size = static_cast<size_t>(st.st_size);
  if (size > MaxInputBytes()) {
    throw InputError(name + ": is " + std::to_string(size >> 20) + " MiB, larger than the " +
                     std::to_string(MaxInputBytes() >> 20) +
                     " MiB an input file may have (set MANITOUR_MAX_INPUT_MB to raise it)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(name + ": cannot open mesh file");
  // A COLLADA file's arrays can be anywhere in it: the whole file (at most MaxInputBytes()).
  const bool collada = ToLower(path.extension().string()) == ".dae";
  std::string head(collada ? size : std::min(size, kHeadBytes), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  CheckMeshHeader(head, size, name);
}

}  // namespace manitour::surface
