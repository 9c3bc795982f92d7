#pragma once
// GSD files (HOOMD-blue's format, which OVITO reads) of ViewFrames, one GSD frame each: GSD file
// layer 2.0, hoomd schema 1.4, written here from the file layer's specification (a 256-byte
// header; the data chunks; the index of 32-byte entries sorted by frame, then name; the name list,
// names separated by 0 bytes, in 64-byte blocks).
//
// Each frame: configuration/step (the run's step, 0 for an aggregate file), dimensions, box (a
// periodic cell's side; else a box around the monomers: HOOMD boxes are centred on the origin);
// particles/N, types ("body<k>"), typeid (the body), position, diameter (2 x radius), velocity
// (float32, SI units); bonds/N, types (the contact states of io/view_frame.hpp), typeid, group
// (the contacts); and every per-monomer and per-contact field, every bit kept, as
// log/particles/<name> and log/bonds/<name> (float64, int32 for integer fields), with log/time_s.
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "dustagg/io/view_frame.hpp"

namespace dustagg {

class GsdWriter {
 public:
  explicit GsdWriter(std::ostream& out);
  void add_frame(const ViewFrame& f);
  // Writes the index, the name list and the header; the stream then holds the whole file.
  void finish();

 private:
  struct Entry {
    uint64_t frame, n, location;
    uint32_t m;
    uint16_t id;
    uint8_t type;
  };
  void chunk(const std::string& name, uint8_t type, uint64_t n, uint32_t m, const void* data, std::size_t bytes);
  template <class T> void chunk(const std::string& name, uint8_t type, uint64_t n, uint32_t m, const std::vector<T>& v) {
    chunk(name, type, n, m, v.data(), v.size() * sizeof(T));
  }
  void field(const std::string& prefix, const ViewField& f, std::size_t rows);
  uint16_t name_id(const std::string& name);

  std::ostream& out_;
  uint64_t at_ = 0, frame_ = 0;
  std::vector<Entry> index_;
  std::vector<std::string> names_;
};

// next_frame is called until it returns false, filling one frame each time (a run's snapshots are
// read one at a time: 1e5 monomers are 10 MB a frame).
void write_gsd(const std::string& path, const std::function<bool(ViewFrame&)>& next_frame);

}  // namespace dustagg
