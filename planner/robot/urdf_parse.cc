#include "planner/robot/urdf_parse.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <map>
#include <mutex>
#include <string>

#include "planner/common/error.h"

namespace manitour::robot {
namespace {

// Keeps the first error and the first warning urdfdom logs while a URDF is parsed.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (first_error.empty()) first_error = text;
    } else if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN && first_warning.empty()) {
      first_warning = text;
    }
  }
  std::string first_error;
  std::string first_warning;
};

}  // namespace

urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& urdf_xml, const std::string& source) {
  urdf::ModelInterfaceSharedPtr model;
  std::string reason;
  {
    static std::mutex mutex;  // console_bridge's output handler is process-wide
    std::lock_guard<std::mutex> lock(mutex);
    CapturingHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      // TinyXML 2.6.2 steps over a UTF-8 character by its lead byte's length: a lead byte in the
      // last three bytes made it read past the text's end (urdf fuzz finding, ASan
      // heap-buffer-overflow in TiXmlBase::ReadName). Whitespace after the root is still XML.
      model = urdf::parseURDF(urdf_xml + "\n\n\n\n");
    } catch (const std::exception& e) {
      handler.first_error = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
    reason = !handler.first_error.empty() ? handler.first_error : handler.first_warning;
  }
  if (!model || !model->getRoot()) {
    for (char& c : reason) {
      if (c == '\n') c = ' ';
    }
    throw InputError(source + ": not a valid URDF (expected a <robot> with links and joints): " +
                     (!model ? (reason.empty() ? std::string("urdfdom could not parse it") : reason)
                             : std::string("no root link")));
  }
  // urdfdom accepts a joint from a link to itself and a link that is the child of two joints
  // (fuzz finding: the tree then loops, and walking it never ends): a URDF is a tree.
  std::map<std::string, std::string> parent_joint_of;  // child link → its joint
  for (const auto& [name, joint] : model->joints_) {
    if (!joint) continue;
    if (joint->parent_link_name == joint->child_link_name) {
      throw InputError(source + ": joint '" + name + "' joins link '" + joint->child_link_name +
                       "' to itself (expected a tree of links)");
    }
    const auto [it, inserted] = parent_joint_of.emplace(joint->child_link_name, name);
    if (!inserted) {
      throw InputError(source + ": link '" + joint->child_link_name +
                       "' is the child of two joints, '" + it->second + "' and '" + name +
                       "' (expected a tree of links)");
    }
  }
  return model;
}

}  // namespace manitour::robot
