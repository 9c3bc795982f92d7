#include "dustagg/cuda/sort_schedule.hpp"

#include "dustagg/engine/system.hpp"

namespace dustagg {

int64_t contact_sort_interval() { return System::kContactSortInterval; }

}  // namespace dustagg
