#include "planner/common/xml_depth.h"

#include <algorithm>

#include "planner/common/error.h"

namespace manitour {

int XmlNestingDepth(const std::string& xml) {
  int depth = 0, deepest = 0;
  size_t i = 0;
  const size_t n = xml.size();
  auto skip_past = [&](const char* end) {
    const size_t at = xml.find(end, i);
    i = at == std::string::npos ? n : at + std::char_traits<char>::length(end);
  };
  while (i < n) {
    const size_t lt = xml.find('<', i);
    if (lt == std::string::npos) break;
    i = lt + 1;
    if (xml.compare(lt, 4, "<!--") == 0) {
      skip_past("-->");
    } else if (xml.compare(lt, 9, "<![CDATA[") == 0) {
      skip_past("]]>");
    } else if (xml.compare(lt, 2, "<?") == 0) {
      skip_past("?>");
    } else if (xml.compare(lt, 2, "<!") == 0) {
      skip_past(">");
    } else if (xml.compare(lt, 2, "</") == 0) {
      skip_past(">");
      depth = std::max(0, depth - 1);
    } else {
      // A start tag: find its end outside quoted attribute values.
      char quote = 0;
      bool self_closing = false;
      for (; i < n; ++i) {
        const char c = xml[i];
        if (quote != 0) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          self_closing = xml[i - 1] == '/';
          ++i;
          break;
        }
      }
      if (!self_closing)
        deepest = std::max(deepest, ++depth);
      else
        deepest = std::max(deepest, depth + 1);
    }
  }
  return deepest;
}

void CheckXmlNesting(const std::string& xml, const std::string& source, int max_depth) {
  const int depth = XmlNestingDepth(xml);
  if (depth > max_depth) {
    throw InputError(source + ": XML elements nested " + std::to_string(depth) +
                     " deep, more than the " + std::to_string(max_depth) +
                     " a robot description may have");
  }
}

}  // namespace manitour
