// The bag readers on Debian's rosbag_storage: the messages of one topic as raw bytes, decoded by
// bag_messages.cpp.
#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <gaittrust/bag/bag_reader.hpp>
#include <gaittrust/error.hpp>
#include <gaittrust/io/bag_topic_rows.hpp>
#include <gaittrust/text/number_format.hpp>
#include <map>
#include <set>

#include "bag_messages.hpp"
#include "bag_record_lengths.hpp"

namespace gaittrust::bag {

// The bytes of one message, taken out of its chunk by the bounds-checked copy below.
struct MessageBytes {
  std::vector<std::uint8_t> data;
};

}  // namespace gaittrust::bag

namespace rosbag {

// rosbag_storage's own copy (Bag::readMessageDataIntoStream, and MessageInstance::size()) trusts
// the record's lengths: in a damaged bag they point past the chunk, and it reads there (found with
// AddressSanitizer on a bag with flipped bytes). This specialisation for our stream type does
// what the original does, with every length checked against the chunk first.
template <>
void Bag::readMessageDataIntoStream<gaittrust::bag::MessageBytes>(
    IndexEntry const& index_entry, gaittrust::bag::MessageBytes& out) const {
  if (version_ != 200) {  // 1.2 bags: one record read from the file, its size known
    ros::Header header;
    readMessageDataRecord102(index_entry.chunk_pos, header);
    const std::uint8_t* d = record_buffer_.getData();
    out.data.assign(d, d + record_buffer_.getSize());
    return;
  }
  decompressChunk(index_entry.chunk_pos);
  const std::uint8_t* buf = current_buffer_->getData();
  const std::uint64_t size = current_buffer_->getSize();
  std::uint64_t off = index_entry.offset;
  auto u32_at = [&](std::uint64_t at) {
    if (at + 4 > size) {
      throw BagFormatException("record header beyond the end of its chunk");
    }
    std::uint32_t v = 0;
    std::memcpy(&v, buf + at, 4);
    return v;
  };
  for (;;) {
    const std::uint64_t header_len = u32_at(off);
    const std::uint64_t fields_end = off + 4 + header_len;
    const std::uint64_t data_size = u32_at(fields_end);  // checks the header's end too
    const std::uint64_t data_at = fields_end + 4;
    // The header: fields of a uint32 length and "name=value", within header_len.
    int op = -1;
    for (std::uint64_t f = off + 4; f < fields_end;) {
      const std::uint64_t len = u32_at(f);
      if (f + 4 + len > fields_end) {
        throw BagFormatException("record header field beyond its header");
      }
      const char* field = reinterpret_cast<const char*>(buf + f + 4);
      if (len == 4 && std::memcmp(field, "op=", 3) == 0) {
        op = static_cast<unsigned char>(field[3]);
      }
      f += 4 + len;
    }
    if (op == OP_MSG_DATA) {
      if (data_at + data_size > size) {
        throw BagFormatException("message data beyond the end of its chunk");
      }
      out.data.assign(buf + data_at, buf + data_at + data_size);
      return;
    }
    if (op != OP_MSG_DEF && op != OP_CONNECTION) {
      throw BagFormatException("Expected MSG_DATA op not found");
    }
    off = data_at;  // as the original: the next header follows this one's data size field
  }
}

}  // namespace rosbag

namespace gaittrust::bag {

namespace {

struct RawMessage {
  double receive_time_s = 0.0;
  std::vector<std::uint8_t> data;
};

struct TopicMessages {
  std::string datatype, md5sum, definition;
  std::vector<RawMessage> messages;
};

// Every message of `topic` in the bag's (receive time) order. InputError naming the bag and the
// topic when the bag does not read, lacks the topic or mixes types on it.
TopicMessages read_topic(const std::string& bag_path, const std::string& topic) {
  const std::string where = "topic " + topic;
  // Before rosbag reserves what the lengths say (it asserts when that fails).
  if (const auto problem = detail::bag_length_problem(bag_path)) {
    throw InputError(bag_path, where, "expected a readable ROS 1 bag (" + *problem + ")");
  }
  try {
    rosbag::Bag bag;
    bag.open(bag_path, rosbag::bagmode::Read);
    const std::string wanted = io::without_leading_slash(topic);
    rosbag::View view(bag, [&wanted](const rosbag::ConnectionInfo* c) {
      return io::without_leading_slash(c->topic) == wanted;
    });
    const auto connections = view.getConnections();
    if (connections.empty()) {
      std::set<std::string> topics;
      rosbag::View all(bag);
      for (const auto* c : all.getConnections()) {
        topics.insert(c->topic + " (" + c->datatype + ")");
      }
      std::string list;
      for (const auto& t : topics) {
        list += (list.empty() ? "" : ", ") + t;
      }
      throw InputError(bag_path, where,
                       "expected the topic in the bag, which has " +
                           (list.empty() ? std::string("no topics") : list));
    }
    TopicMessages out;
    out.datatype = connections.front()->datatype;
    out.md5sum = connections.front()->md5sum;
    out.definition = connections.front()->msg_def;
    for (const auto* c : connections) {
      if (c->datatype != out.datatype || c->md5sum != out.md5sum) {
        throw InputError(
            bag_path, where,
            detail::one_type_expected(out.datatype, out.md5sum, c->datatype, c->md5sum));
      }
    }
    for (const rosbag::MessageInstance& m : view) {
      RawMessage raw;
      raw.receive_time_s = m.getTime().toSec();
      MessageBytes bytes;  // not m.size(): it reads the record's lengths unchecked
      m.write(bytes);
      raw.data = std::move(bytes.data);
      out.messages.push_back(std::move(raw));
    }
    if (out.messages.empty()) {
      throw InputError(bag_path, where, "expected messages on the topic, got none");
    }
    return out;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    // rosbag's own exceptions (a file that is not a bag, truncated, unindexed, a bad chunk) and
    // those of its decompressors.
    throw InputError(bag_path, where,
                     std::string("expected a readable ROS 1 bag (rosbag: ") + e.what() + ")");
  }
}

std::string message_where(const std::string& topic, std::size_t k, double receive_time_s) {
  return "topic " + topic + ", message " + std::to_string(k) + " (received at " +
         io::format_number(receive_time_s) + " s)";
}

}  // namespace

bool rosbag_support() {
  return true;
}

Trajectory read_bag_trajectory(const std::string& bag_path, const BagPoseTopic& query) {
  const TopicMessages msgs = read_topic(bag_path, query.topic);
  const std::string where = "topic " + query.topic;
  detail::PoseType type{};
  if (!detail::pose_type_of(msgs.datatype, msgs.md5sum, type)) {
    throw InputError(bag_path, where,
                     std::string("expected ") + detail::kPoseTypes + ", got " + msgs.datatype);
  }
  const bool tf = type == detail::PoseType::tf;
  if (tf && (query.parent_frame.empty() || query.child_frame.empty())) {
    throw InputError(bag_path, where,
                     "expected --frames PARENT CHILD to pick a transform from " + msgs.datatype);
  }
  if (!tf && !(query.parent_frame.empty() && query.child_frame.empty())) {
    throw InputError(bag_path, where,
                     "expected --frames only with a tf topic, got " + msgs.datatype);
  }
  const std::string parent = io::without_leading_slash(query.parent_frame);
  const std::string child = io::without_leading_slash(query.child_frame);
  std::vector<std::pair<std::vector<detail::FramedPose>, std::string>> decoded;
  for (std::size_t k = 0; k < msgs.messages.size(); ++k) {
    const RawMessage& m = msgs.messages[k];
    const std::string at = message_where(query.topic, k, m.receive_time_s);
    try {
      decoded.emplace_back(detail::decode_poses(type, m.data.data(), m.data.size()), at);
    } catch (const detail::MessageTooShort& e) {
      throw InputError(bag_path, at, "expected a whole " + msgs.datatype + ": " + e.what());
    }
  }
  return io::trajectory_of_poses(bag_path, where, decoded, tf, parent, child);
}

PhaseLog read_bag_phase_log(const std::string& bag_path, const std::string& topic) {
  const TopicMessages msgs = read_topic(bag_path, topic);
  const std::string where = "topic " + topic;
  const bool plain = detail::is_float64(msgs.datatype, msgs.md5sum);
  if (!plain && !detail::is_stamped_float64(msgs.definition)) {
    throw InputError(bag_path, where,
                     "expected std_msgs/Float64 or a stamped phase (Header header, then float64), "
                     "got " +
                         msgs.datatype);
  }
  std::vector<std::pair<double, double>> rows;  // time, phase
  for (std::size_t k = 0; k < msgs.messages.size(); ++k) {
    const RawMessage& m = msgs.messages[k];
    std::pair<double, double> row;
    try {
      row = plain
                ? std::pair{m.receive_time_s, detail::decode_float64(m.data.data(), m.data.size())}
                : detail::decode_stamped_float64(m.data.data(), m.data.size());
    } catch (const detail::MessageTooShort& e) {
      throw InputError(bag_path, message_where(topic, k, m.receive_time_s),
                       "expected a whole " + msgs.datatype + ": " + e.what());
    }
    if (!std::isfinite(row.second) || std::fabs(row.second) > 1e12) {
      throw InputError(bag_path, message_where(topic, k, m.receive_time_s),
                       "expected a finite phase (in cycles), got " + io::format_number(row.second));
    }
    rows.push_back(row);
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<double, double>> unique;  // the later message of one instant kept
  for (const auto& r : rows) {
    if (!unique.empty() && unique.back().first == r.first) {
      unique.back() = r;
    } else {
      unique.push_back(r);
    }
  }
  PhaseLog log;
  for (const auto& [t, value] : unique) {
    log.append(t, value);
  }
  if (log.timestamp_s.size() < 2) {
    throw InputError(bag_path, where, "expected at least two phase messages at different times");
  }
  return log;
}

JointLog read_bag_joint_log(const std::string& bag_path, const std::string& topic) {
  const TopicMessages msgs = read_topic(bag_path, topic);
  const std::string where = "topic " + topic;
  if (!detail::is_joint_state(msgs.datatype, msgs.md5sum)) {
    throw InputError(bag_path, where, "expected sensor_msgs/JointState, got " + msgs.datatype);
  }
  std::vector<std::pair<detail::JointStateMessage, std::size_t>> states;  // with their index
  for (std::size_t k = 0; k < msgs.messages.size(); ++k) {
    const RawMessage& m = msgs.messages[k];
    try {
      states.emplace_back(detail::decode_joint_state(m.data.data(), m.data.size()), k);
    } catch (const detail::MessageTooShort& e) {
      throw InputError(bag_path, message_where(topic, k, m.receive_time_s),
                       "expected a whole " + msgs.datatype + ": " + e.what());
    }
  }
  return io::joint_log_of_states(bag_path + " (" + where + ")", std::move(states));
}

std::string read_bag_string(const std::string& bag_path, const std::string& topic) {
  const TopicMessages msgs = read_topic(bag_path, topic);
  if (!detail::is_string(msgs.datatype, msgs.md5sum)) {
    throw InputError(bag_path, "topic " + topic, "expected std_msgs/String, got " + msgs.datatype);
  }
  const RawMessage& m = msgs.messages.back();  // a latched description: the last one holds
  try {
    return detail::decode_string(m.data.data(), m.data.size());
  } catch (const detail::MessageTooShort& e) {
    throw InputError(bag_path, message_where(topic, msgs.messages.size() - 1, m.receive_time_s),
                     "expected a whole std_msgs/String: " + std::string(e.what()));
  }
}

}  // namespace gaittrust::bag
