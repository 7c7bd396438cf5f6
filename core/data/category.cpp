#include "core/data/category.hpp"

#include <algorithm>
#include <span>
#include <string>

namespace motbench {

std::string_view kitti_type_name(Category c) {
  switch (c) {
    case Category::Car:
      return "Car";
    case Category::Pedestrian:
      return "Pedestrian";
    case Category::Cyclist:
      return "Cyclist";
    case Category::Van:
      return "Van";
    case Category::PersonSitting:
      return "Person_sitting";
    case Category::DontCare:
      return "DontCare";
    case Category::Other:
      return "Misc";
  }
  return "Misc";
}

namespace {

// Case-insensitive (ASCII) equality with a lower-case name, without building a copy: type
// names are looked up once per file row.
bool equals_lower_case(std::string_view lower, std::string_view name) {
  return std::equal(lower.begin(), lower.end(), name.begin(), name.end(), [](char l, char c) {
    return l == (c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c);
  });
}

std::optional<Category> look_up(std::span<const TypeMapping> table, std::string_view name) {
  for (const auto& entry : table)
    if (equals_lower_case(entry.type, name)) return entry.category;
  return std::nullopt;
}

constexpr TypeMapping kKittiTypes[] = {
    {"car", Category::Car},
    {"van", Category::Van},
    {"truck", Category::Other},
    {"pedestrian", Category::Pedestrian},
    {"person_sitting", Category::PersonSitting},
    {"person",
     Category::PersonSitting},  // the tracking labels' spelling (TrackEval: person sitting)
    {"cyclist", Category::Cyclist},
    {"tram", Category::Other},
    {"misc", Category::Other},
    {"dontcare", Category::DontCare}};

// rider -> Other: in the VoD tracking labels 98 % of the rider boxes lie within 1 m of a
// `cyclist` box (the cyclist box holds bicycle and rider), and 4D_Radar_MOT's evaluation keeps
// rider as a class of its own that is never evaluated; counting it as a cyclist would double
// every cyclist.
constexpr TypeMapping kVodTypes[] = {{"car", Category::Car},
                                     {"pedestrian", Category::Pedestrian},
                                     {"cyclist", Category::Cyclist},
                                     {"dontcare", Category::DontCare},
                                     {"rider", Category::Other},
                                     {"bicycle", Category::Other},
                                     {"bicycle_rack", Category::Other},
                                     {"human_depiction", Category::Other},
                                     {"moped_scooter", Category::Other},
                                     {"motor", Category::Other},
                                     {"truck", Category::Other},
                                     {"ride_other", Category::Other},
                                     {"vehicle_other", Category::Other},
                                     {"ride_uncertain", Category::Other}};

// category_name's table, in enum order.
constexpr TypeMapping kCategoryNames[] = {{"car", Category::Car},
                                          {"pedestrian", Category::Pedestrian},
                                          {"cyclist", Category::Cyclist},
                                          {"van", Category::Van},
                                          {"person_sitting", Category::PersonSitting},
                                          {"dontcare", Category::DontCare},
                                          {"other", Category::Other}};

}  // namespace

std::string_view category_name(Category c) {
  for (const TypeMapping& entry : kCategoryNames)
    if (entry.category == c) return entry.type;
  return "other";
}

std::span<const TypeMapping> kitti_type_mapping() {
  return kKittiTypes;
}

std::span<const TypeMapping> vod_type_mapping() {
  return kVodTypes;
}

std::optional<Category> parse_tracked_category(std::string_view name) {
  const auto c = parse_category(name);
  if (c && (*c == Category::Car || *c == Category::Pedestrian || *c == Category::Cyclist)) return c;
  return std::nullopt;
}

std::optional<Category> parse_category(std::string_view name) {
  return look_up(kCategoryNames, name);
}

std::optional<Category> map_type(std::span<const TypeMapping> mapping, std::string_view type) {
  return look_up(mapping, type);
}

std::optional<Category> parse_kitti_type(std::string_view type) {
  return look_up(kKittiTypes, type);
}

std::optional<Category> parse_vod_type(std::string_view type) {
  return look_up(kVodTypes, type);
}

}  // namespace motbench
