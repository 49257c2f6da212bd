#include "scenarios/run/timeseries_csv.hpp"

#include <iomanip>
#include <ostream>
#include <stdexcept>
#include <system_error>

namespace lgsim {

void writeTimeseriesHeader(std::ostream& s, const std::vector<std::string>& extra_columns) {
  s << "t_s,x_m,v_mps,wheel_omega_radps,slip,mu,Fz_main_N,Fz_nose_N,brake_pressure_Pa,brake_torque_Nm,"
       "command_pressure_Pa,runway";
  for (const auto& c : extra_columns) s << "," << c;
  s << "\n";
}

void writeTimeseriesRow(std::ostream& s, const OutputRow& r) {
  s << r.t_s << "," << r.x_m << "," << r.v_mps << "," << r.wheel_omega_radps << "," << r.slip << "," << r.mu << ","
    << r.Fz_main_N << "," << r.Fz_nose_N << "," << r.brake_pressure_Pa << "," << r.brake_torque_Nm << ","
    << r.command_pressure_Pa << "," << r.runway;
  for (double v : r.extra) s << "," << v;
  s << "\n";
}

TimeseriesCsvSink::TimeseriesCsvSink(std::filesystem::path path) : path_(std::move(path)), tmp_(path_.string() + ".tmp") {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
  out_ << std::setprecision(9);
}

TimeseriesCsvSink::~TimeseriesCsvSink() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void TimeseriesCsvSink::columns(const std::vector<std::string>& extra_columns) {
  writeTimeseriesHeader(out_, extra_columns);
  header_written_ = true;
}

void TimeseriesCsvSink::row(const OutputRow& row) {
  if (!header_written_) columns({});
  writeTimeseriesRow(out_, row);
}

void TimeseriesCsvSink::commit() {
  if (!header_written_) columns({});
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
  out_.close();
  std::filesystem::rename(tmp_, path_);
  committed_ = true;
}

}  // namespace lgsim
