#pragma once
// Category: what an object is, as far as tracking and evaluation care. Car, Pedestrian and
// Cyclist are tracked and evaluated; Van and PersonSitting are KITTI's distractor classes;
// DontCare marks ignore regions; everything else is Other.

#include <optional>
#include <span>
#include <string_view>

namespace motbench {

enum class Category : unsigned char {
  Car,
  Pedestrian,
  Cyclist,
  Van,
  PersonSitting,
  DontCare,
  Other
};

inline constexpr Category kTrackedCategories[] = {Category::Car, Category::Pedestrian,
                                                  Category::Cyclist};

// "car", "pedestrian", "cyclist", "van", "person_sitting", "dontcare", "other".
std::string_view category_name(Category c);
// KITTI's spelling: "Car", "Pedestrian", "Cyclist", "Van", "Person_sitting", "DontCare".
std::string_view kitti_type_name(Category c);
// Lower-case name of a tracked class ("car", "Car", "CAR" all work); nothing when unknown.
std::optional<Category> parse_tracked_category(std::string_view name);
// Any category by its `category_name` (any case); nothing when unknown.
std::optional<Category> parse_category(std::string_view name);

// A KITTI type (Car, Van, Truck, Pedestrian, Person_sitting or Person as the tracking labels
// write it, Cyclist, Tram, Misc, DontCare; any case); Truck, Tram and Misc are Other. Nothing when
// the name is not a KITTI type.
std::optional<Category> parse_kitti_type(std::string_view type);

// One row of a dataset's class mapping: a type name as its label files write it (lower case;
// matched in any case) and the category it stands for.
struct TypeMapping {
  std::string_view type;
  Category category;
};
// The mappings parse_kitti_type and parse_vod_type apply, row by row.
std::span<const TypeMapping> kitti_type_mapping();
std::span<const TypeMapping> vod_type_mapping();
// The category of `type` (any case) in `mapping`; nothing when it lists no such type.
std::optional<Category> map_type(std::span<const TypeMapping> mapping, std::string_view type);

// A View-of-Delft type: car, pedestrian, cyclist and dontcare map to themselves; rider (the
// person on a bicycle, already inside its `cyclist` box), bicycle (without rider, mostly
// parked), bicycle_rack, human_depiction, moped_scooter, motor, truck, ride_other,
// vehicle_other and ride_uncertain are Other (ignored). Nothing when the name is unknown.
std::optional<Category> parse_vod_type(std::string_view type);

}  // namespace motbench
