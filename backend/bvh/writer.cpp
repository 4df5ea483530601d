#include "backend/bvh/writer.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace zebc::bvh {
namespace {

std::string number(double v, int decimals) {
  std::string s = fmt::format("{:.{}f}", v, decimals);
  // A value that rounds to zero is written without its sign.
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

bool valid_name(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (c == '{' || c == '}' || static_cast<unsigned char>(c) <= ' ') return false;
  }
  return true;
}

class Writer {
 public:
  Writer(const Bvh& doc, const WriteOptions& options) : doc_(doc), options_(options), children_(doc.joints.size()) {
    for (JointId j : doc.joints.ids()) {
      if (j.index == 0) continue;  // the root
      const JointId parent = doc.joints[j].parent;
      if (!parent.valid() || parent >= j) throw std::invalid_argument("bvh writer: a joint must come after its parent");
      children_[parent].push_back(j);
    }
  }

  std::string write() {
    out_ += "HIERARCHY\n";
    joint(JointId{0}, 0);
    out_ += "MOTION\n";
    out_ += fmt::format("Frames: {}\n", doc_.frame_count);
    out_ += fmt::format("Frame Time: {}\n", number(doc_.frame_time, options_.frame_time_decimals));
    for (std::size_t f = 0; f < doc_.frame_count; ++f) {
      const auto row = doc_.frame(f);
      bool first = true;
      for (JointId j : file_order_) {
        const Joint& jt = doc_.joints[j];
        for (std::size_t c = 0; c < jt.channels.size(); ++c) {
          if (!first) out_ += ' ';
          first = false;
          out_ += number(row[jt.first_channel + c], options_.decimals);
        }
      }
      out_ += '\n';
    }
    return std::move(out_);
  }

 private:
  void line(int depth, const std::string& text) {
    out_.append(static_cast<std::size_t>(depth), '\t');
    out_ += text;
    out_ += '\n';
  }
  std::string vector(const Eigen::Vector3d& v) const {
    return fmt::format("{} {} {}", number(v.x(), options_.decimals), number(v.y(), options_.decimals),
                       number(v.z(), options_.decimals));
  }

  void joint(JointId j, int depth) {
    const Joint& jt = doc_.joints[j];
    if (!valid_name(jt.name)) throw std::invalid_argument(fmt::format("bvh writer: invalid joint name `{}`", jt.name));
    file_order_.push_back(j);
    line(depth, fmt::format("{} {}", j.index == 0 ? "ROOT" : "JOINT", jt.name));
    line(depth, "{");
    line(depth + 1, "OFFSET " + vector(jt.offset));
    std::string channels = fmt::format("CHANNELS {}", jt.channels.size());
    for (Channel c : jt.channels) channels += fmt::format(" {}", channel_name(c));
    line(depth + 1, channels);
    for (JointId child : children_[j]) joint(child, depth + 1);
    if (children_[j].empty()) {
      line(depth + 1, "End Site");
      line(depth + 1, "{");
      line(depth + 2, "OFFSET " + vector(jt.end_site.value_or(Eigen::Vector3d::Zero())));
      line(depth + 1, "}");
    }
    line(depth, "}");
  }

  const Bvh& doc_;
  const WriteOptions& options_;
  PerJoint<std::vector<JointId>> children_;
  std::vector<JointId> file_order_;
  std::string out_;
};

}  // namespace

std::string write_bvh_text(const Bvh& doc, const WriteOptions& options) {
  if (doc.joints.empty()) throw std::invalid_argument("bvh writer: no joint");
  if (doc.values.size() != doc.frame_count * doc.channel_count) {
    throw std::invalid_argument("bvh writer: values do not fill frame_count rows of channel_count");
  }
  return Writer(doc, options).write();
}

}  // namespace zebc::bvh
