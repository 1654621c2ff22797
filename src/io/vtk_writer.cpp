#include "io/vtk_writer.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>

#include "io/atomic_file.hpp"

namespace freshflow::io {
namespace {

/// A DataArray in VTK's inline binary form: a UInt64 byte count, then the values.
template <class T>
std::string data_array(const std::string& type, const std::string& name, int components,
                       const std::vector<T>& values) {
  const std::uint64_t bytes = values.size() * sizeof(T);
  std::vector<unsigned char> raw(sizeof(bytes) + bytes);
  std::memcpy(raw.data(), &bytes, sizeof(bytes));
  if (bytes) std::memcpy(raw.data() + sizeof(bytes), values.data(), bytes);
  const std::string name_attr = name.empty() ? "" : fmt::format(" Name=\"{}\"", name);
  return fmt::format(
      "<DataArray type=\"{}\"{} NumberOfComponents=\"{}\" format=\"binary\">{}</DataArray>\n", type,
      name_attr, components, base64(raw.data(), raw.size()));
}

template <int D>
std::vector<double> as_xyz(const std::vector<Vec<D>>& v) {
  std::vector<double> out(3 * v.size(), 0.0);
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int a = 0; a < D; ++a) out[3 * i + a] = v[i][a];
  return out;
}

template <class T, class F>
std::vector<T> convert(std::size_t n, F&& f) {
  std::vector<T> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = f(i);
  return out;
}

}  // namespace

std::string base64(const unsigned char* data, std::size_t size) {
  static constexpr char table[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve(4 * ((size + 2) / 3));
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t b0 = data[i];
    const std::uint32_t b1 = i + 1 < size ? data[i + 1] : 0;
    const std::uint32_t b2 = i + 2 < size ? data[i + 2] : 0;
    const std::uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
    out += table[(triple >> 18) & 63];
    out += table[(triple >> 12) & 63];
    out += i + 1 < size ? table[(triple >> 6) & 63] : '=';
    out += i + 2 < size ? table[triple & 63] : '=';
  }
  return out;
}

template <int D>
std::string vtu_document(const Particles<D>& p) {
  const std::size_t n = p.size();
  std::string doc;
  doc += "<?xml version=\"1.0\"?>\n";
  doc +=
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n";
  doc +=
      fmt::format("<UnstructuredGrid>\n<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);
  doc += "<PointData Scalars=\"pressure\" Vectors=\"velocity\">\n";
  doc += data_array("Float64", "pressure", 1, p.pressure);
  doc += data_array("Float64", "velocity", 3, as_xyz<D>(p.velocity));
  doc += data_array("Float64", "number_density", 1, p.number_density);
  doc += data_array("UInt8", "type", 1, convert<std::uint8_t>(n, [&](std::size_t i) {
                      return static_cast<std::uint8_t>(p.type[i]);
                    }));
  doc += data_array("UInt8", "free_surface", 1, p.free_surface);
  doc += data_array("Int32", "wall_layer", 1, p.wall_layer);
  doc += data_array("UInt8", "phase", 1, p.material);
  doc += data_array("Int32", "body", 1, p.body);
  doc += data_array("Float64", "shearing_time", 1, p.shearing_time);
  doc += data_array("Float64", "shear_rate", 1, p.shear_rate);
  doc += data_array("Float64", "viscosity", 1, p.viscosity);
  if (!p.bodies.empty()) doc += data_array("Float64", "mean_viscosity", 1, p.mean_viscosity);
  doc += "</PointData>\n<Points>\n";
  doc += data_array("Float64", "", 3, as_xyz<D>(p.position));
  doc += "</Points>\n<Cells>\n";
  doc += data_array("Int64", "connectivity", 1, convert<std::int64_t>(n, [](std::size_t i) {
                      return static_cast<std::int64_t>(i);
                    }));
  doc += data_array("Int64", "offsets", 1, convert<std::int64_t>(n, [](std::size_t i) {
                      return static_cast<std::int64_t>(i + 1);
                    }));
  doc += data_array("UInt8", "types", 1, std::vector<std::uint8_t>(n, 1));  // VTK_VERTEX
  doc += "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return doc;
}

void PvdSeries::add(double time, const std::string& relative_file) {
  entries_.emplace_back(time, relative_file);
  write();
}

void PvdSeries::restore(std::vector<std::pair<double, std::string>> entries) {
  entries_ = std::move(entries);
  write();
}

void PvdSeries::write() const {
  std::string doc =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, file] : entries_)
    doc += fmt::format("  <DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", t, file);
  doc += "</Collection>\n</VTKFile>\n";
  write_file_atomically(path_, doc);
}

template std::string vtu_document(const Particles<2>&);
template std::string vtu_document(const Particles<3>&);

}  // namespace freshflow::io
