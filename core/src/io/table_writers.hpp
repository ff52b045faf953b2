#pragma once
// The one write dispatcher of the table files: a table kind (trust, timing) hands its writer for
// each format, format_table picks the one of the format asked for (and checks the ROS 2 node name
// before the ROS 2 writer runs).
#include <gaittrust/io/table_file.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io::detail {

// Throws InputError unless `name` is a valid ROS 2 node name (valid_ros2_node_name).
void check_ros2_node_name(std::string_view name);

template <class Table>
struct TableWriters {
  std::string (*json)(const Table&);
  std::string (*csv)(const Table&);
  std::string (*yaml)(const Table&);
  std::string (*cpp)(const Table&);
  std::string (*ros2)(const Table&, const std::string& node_name);
};

template <class Table>
std::string format_table(const Table& table, TableFileFormat format, std::string_view ros2_node,
                         const TableWriters<Table>& writers) {
  switch (format) {
    case TableFileFormat::json:
      return writers.json(table);
    case TableFileFormat::csv:
      return writers.csv(table);
    case TableFileFormat::yaml:
      return writers.yaml(table);
    case TableFileFormat::cpp:
      return writers.cpp(table);
    case TableFileFormat::ros2:
      check_ros2_node_name(ros2_node);
      return writers.ros2(table, std::string(ros2_node));
  }
  return {};
}

}  // namespace gaittrust::io::detail
