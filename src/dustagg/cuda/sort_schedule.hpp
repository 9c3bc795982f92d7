#pragma once
// The engine's contact re-sort schedule (System::kContactSortInterval) for the CUDA sources, which
// do not include the engine's host-only headers.
#include <cstdint>

namespace dustagg {

int64_t contact_sort_interval();

}  // namespace dustagg
