#include "apps/uvms_mission/mission_summary.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>

#include "apps/common/json_writer.hpp"

namespace uvms::apps {

void writeSummaryJson(const MissionSummary& s, std::ostream& out) {
  JsonWriter json(out);
  json.beginObject();
  json.key("outcome").value(s.outcome);
  json.key("reason").value(s.reason);
  json.key("mission_time").value(s.mission_time);
  json.key("wall_time").value(s.wall_time);
  json.key("recovered").value(s.recovered);
  json.key("abort_cause").value(s.abort_cause);
  json.key("surfaced").value(s.surfaced);
  json.key("final_depth").value(s.final_depth);
  json.key("scenario").value(s.scenario);
  json.key("seed").value(static_cast<double>(s.seed));
  json.key("phases").beginArray();
  for (const PhaseRecord& phase : s.phases) {
    json.beginObject();
    json.key("name").value(phase.name);
    json.key("start").value(phase.start);
    json.key("duration").value(phase.duration);
    json.endObject();
  }
  json.endArray();
  json.key("probe_points_planned").value(s.probe_points_planned);
  json.key("probe_points").beginArray();
  for (const ProbePointRecord& p : s.probe_points) {
    json.beginObject();
    json.key("index").value(p.index);
    json.key("attempts").value(p.attempts);
    json.key("probed").value(p.probed);
    json.key("probed_time").value(p.probed_time);
    json.key("desired_force").value(p.desired_force);
    json.key("force_tolerance").value(p.force_tolerance);
    json.key("samples").value(p.samples);
    json.key("rms_error").value(p.rms_error);
    json.key("peak_force").value(p.peak_force);
    json.key("settled_mean").value(p.settled_mean);
    json.key("settled_min").value(p.settled_min);
    json.key("settled_max").value(p.settled_max);
    json.key("within_band").value(p.within_band);
    json.key("contact_samples").value(p.contact_samples);
    json.key("contact_rms_error").value(p.contact_rms_error);
    json.key("overshoot").value(p.overshoot);
    json.key("time_to_band").value(p.time_to_band);
    json.key("in_band_fraction").value(p.in_band_fraction);
    json.key("cp_window_force_error").value(p.cp_window_force_error);
    json.endObject();
  }
  json.endArray();
  json.key("cp_readings").beginArray();
  for (const CpReadingRecord& record : s.cp_readings) {
    const mission::CpPointReading& r = record.reading;
    json.beginObject();
    json.key("point").value(r.point);
    json.key("time").value(r.time);
    json.key("window_start").value(r.window_start);
    json.key("potential").value(r.potential);
    json.key("spread").value(r.spread);
    json.key("drift").value(r.drift);
    json.key("samples").value(r.samples);
    json.key("force_mean").value(r.force_mean);
    json.key("force_min").value(r.force_min);
    json.key("force_max").value(r.force_max);
    json.key("angle").value(r.location.angle);
    json.key("height").value(r.location.height);
    json.key("reference_electrode").value(r.reference_electrode);
    json.key("true_potential").value(record.true_potential);
    json.endObject();
  }
  json.endArray();
  json.key("detachments").value(s.detachments);
  json.key("magnet_events").beginArray();
  for (const MagnetRecord& m : s.magnet_events) {
    json.beginObject();
    json.key("time").value(m.time);
    json.key("type").value(m.type);
    json.key("phase").value(m.phase);
    json.key("probe_point").value(m.probe_point);
    json.key("tension").value(m.tension);
    json.key("moment").value(m.moment);
    json.endObject();
  }
  json.endArray();
  json.key("body_contacts").beginArray();
  for (const BodyContactRecord& b : s.body_contacts) {
    json.beginObject();
    json.key("body").value(b.body);
    json.key("episodes").value(b.episodes);
    json.key("max_force").value(b.max_force);
    json.key("contact_time").value(b.contact_time);
    json.key("first_time").value(b.first_time);
    json.key("first_phase").value(b.first_phase);
    json.key("first_probe_point").value(b.first_probe_point);
    json.endObject();
  }
  json.endArray();
  json.key("tick_faults").value(s.tick_faults);
  json.key("first_fault").value(s.first_fault);
  json.key("faults").beginArray();
  for (const FaultRecord& f : s.faults) {
    json.beginObject();
    json.key("device").value(f.device);
    json.key("reason").value(f.reason);
    json.key("time").value(f.time);
    json.key("start").value(f.start >= 0.0 ? f.start : f.time);
    json.key("phase").value(f.phase);
    json.key("recovered").value(f.recovered);
    json.key("cleared").value(f.cleared);
    json.key("latched").value(f.latched);
    json.endObject();
  }
  json.endArray();
  json.key("magnet_peak_moment").value(s.magnet_peak_moment);
  json.key("errors").value(s.errors);
  json.key("tick_cpu").beginObject();
  json.key("median").value(s.tick_cpu_median);
  json.key("p99").value(s.tick_cpu_p99);
  json.key("max").value(s.tick_cpu_max);
  json.endObject();
  json.key("world").value(s.world);
  json.key("tree_end");
  if (s.tree_end) {
    json.beginObject();
    json.key("time").value(s.tree_end->time);
    json.key("depth").value(s.tree_end->depth);
    json.key("surfaced").value(s.tree_end->surfaced);
    json.key("magnet_attached").value(s.tree_end->magnet_attached);
    json.key("piston").value(s.tree_end->piston);
    json.key("arm_fold_error").value(s.tree_end->arm_fold_error);
    json.key("arms_folded").value(s.tree_end->arms_folded);
    json.endObject();
  } else {
    json.null();
  }
  json.key("after_tree");
  if (s.after_tree) {
    json.beginObject();
    json.key("floated_up").value(s.after_tree->floated_up);
    json.key("duration").value(s.after_tree->duration);
    json.endObject();
  } else {
    json.null();
  }
  const NavigationErrorRecord& nav = s.navigation;
  json.key("navigation").beginObject();
  json.key("samples").value(static_cast<double>(nav.samples));
  json.key("initial_position_error").value(nav.initial_position);
  json.key("position_error_rms").value(nav.position_rms);
  json.key("position_error_max").value(nav.position_max);
  json.key("final_drift").value(nav.final_drift);
  json.key("heading_error_rms").value(nav.heading_rms);
  json.key("heading_error_max").value(nav.heading_max);
  json.key("velocity_error_rms").value(nav.velocity_rms);
  json.key("max_position_stddev").value(nav.max_position_stddev);
  json.endObject();
  json.key("overruns").value(static_cast<double>(s.overruns));
  json.key("worst_lateness").value(s.worst_lateness);
  json.key("worst_lateness_at").value(s.worst_lateness_at);
  json.key("worst_wakeup_latency").value(s.worst_wakeup_latency);
  json.key("links").beginArray();
  for (const LinkRecord& link : s.links) {
    json.beginObject();
    json.key("name").value(link.name);
    json.key("wire").value(link.wire);
    json.key("packets").value(link.packets);
    json.key("rejected").value(link.rejected);
    json.key("foreign").value(link.foreign);
    json.key("dropped").value(link.dropped);
    json.key("feedback_updates").value(static_cast<double>(link.feedback_updates));
    json.key("late").value(static_cast<double>(link.late));
    json.key("median_gap").value(link.median_gap);
    json.key("max_gap").value(link.max_gap);
    json.endObject();
  }
  json.endArray();
  json.key("realtime");
  if (s.realtime) {
    json.beginObject();
    writeRealtimeJson(*s.realtime, json);
    json.endObject();
  } else {
    json.null();
  }
  json.key("log_path").value(s.log_path);
  json.key("log_errors").value(static_cast<double>(s.log_errors));
  json.key("log_error").value(s.log_error);
  json.endObject();
  out << '\n';
}

void printSummary(const MissionSummary& s, std::ostream& out) {
  const auto flags = out.flags();
  out << std::fixed << std::setprecision(1);
  out << "\n=== mission summary ===\n";
  out << "phases:\n";
  for (const PhaseRecord& phase : s.phases) {
    out << "  " << std::left << std::setw(10) << phase.name << std::right << " from "
        << std::setw(7) << phase.start << " s  for " << std::setw(6) << phase.duration << " s\n";
  }
  out << "probe points: " << s.probe_points.size() << " of " << s.probe_points_planned
      << " visited\n";
  for (const ProbePointRecord& p : s.probe_points) {
    out << "  #" << p.index << (p.probed ? "  probed " : "  NOT probed ") << std::setprecision(2)
        << "settled " << p.settled_mean << " N [" << p.settled_min << ", " << p.settled_max
        << "] (desired " << p.desired_force << " +- " << p.force_tolerance << ")"
        << (p.within_band ? " in band" : " OUT OF BAND") << ", rms error " << p.rms_error
        << " N, peak " << p.peak_force << " N, " << p.attempts << " touch(es)\n"
        << "      over the contact: rms error " << p.contact_rms_error << " N, overshoot "
        << p.overshoot << " N, " << std::setprecision(1) << p.time_to_band << " s to the band, "
        << std::setprecision(0) << p.in_band_fraction * 100.0 << " % in band";
    if (p.cp_window_force_error >= 0.0) {
      out << std::setprecision(2) << ", force error during the CP reading "
          << p.cp_window_force_error << " N";
    } else {
      out << ", no CP reading";
    }
    out << '\n' << std::setprecision(1);
  }
  out << "CP readings: " << s.cp_readings.size() << "\n";
  for (const CpReadingRecord& record : s.cp_readings) {
    const mission::CpPointReading& r = record.reading;
    out << "  #" << r.point << std::setprecision(4) << "  " << r.potential << " V vs "
        << r.reference_electrode << std::setprecision(1) << " (spread " << r.spread * 1e3 << " mV, "
        << r.samples << " readings; force " << r.force_mean << " N [" << r.force_min << ", "
        << r.force_max << "]) at " << std::setprecision(3) << r.location.angle << " rad, "
        << r.location.height << " m";
    if (std::isfinite(record.true_potential)) {
      out << std::setprecision(4) << "; simulated field " << record.true_potential << " V";
    }
    out << '\n' << std::setprecision(1);
  }
  out << "magnet: " << s.detachments << " detachment(s)\n";
  for (const MagnetRecord& m : s.magnet_events) {
    out << "  " << std::setw(7) << m.time << " s  " << m.type << " during " << m.phase;
    if (m.probe_point > 0) {
      out << " (point " << m.probe_point << ")";
    }
    out << std::setprecision(2) << ", tension " << m.tension << " N, moment " << m.moment
        << " N m\n"
        << std::setprecision(1);
  }
  if (s.magnet_peak_moment >= 0.0) {
    out << std::setprecision(2) << "  largest tipping moment while attached "
        << s.magnet_peak_moment << " N m\n"
        << std::setprecision(1);
  }
  out << "vehicle on the structure: ";
  if (s.body_contacts.empty()) {
    out << "no hull part or arm link touched it\n";
  } else {
    out << s.body_contacts.size() << " of its bodies touched it\n";
  }
  for (const BodyContactRecord& b : s.body_contacts) {
    out << "  " << b.body << ": " << b.episodes << " contact(s), " << b.contact_time
        << " s in all, max " << b.max_force << " N; first at " << b.first_time << " s during "
        << b.first_phase;
    if (b.first_probe_point > 0) {
      out << " (point " << b.first_probe_point << ")";
    }
    out << '\n';
  }
  if (s.tick_faults > 0) {
    out << "control: " << s.tick_faults << " tick(s) held the vehicle; first: " << s.first_fault
        << '\n';
  }
  for (const FaultRecord& f : s.faults) {
    out << "fault: " << f.device << ": " << f.reason << " at " << f.time << " s during " << f.phase;
    if (f.start >= 0.0 && f.start < f.time) {
      out << " (last heard at " << f.start << " s)";
    }
    if (!f.latched) {
      out << " (watched, not latched)";
    }
    if (f.recovered >= 0.0) {
      out << "; reported ok again at " << f.recovered << " s"
          << (f.latched ? " (still latched)" : "");
    }
    if (f.cleared >= 0.0) {
      out << "; cleared by the mission at " << f.cleared << " s";
    }
    out << '\n';
  }
  for (const std::string& error : s.errors) {
    out << "error: " << error << '\n';
  }
  if (s.tree_end) {
    const TreeEndRecord& end = *s.tree_end;
    out << "tree ended at " << end.time << " s: depth " << std::setprecision(2) << end.depth << " m"
        << (end.surfaced ? " (surfaced)" : " (below the surface)") << ", magnet "
        << (end.magnet_attached ? "ATTACHED" : "free") << ", piston " << end.piston << " m, arms "
        << (end.arms_folded ? "folded" : "NOT FOLDED") << "\n"
        << std::setprecision(1);
  }
  if (s.after_tree && s.after_tree->floated_up) {
    out << "after the tree: thrusters off, floated up for " << s.after_tree->duration << " s\n";
  }
  out << "mission time " << s.mission_time << " s (" << s.wall_time << " s real), final depth "
      << std::setprecision(2) << s.final_depth << " m" << (s.surfaced ? " (surfaced)" : "") << '\n';
  if (s.navigation.samples > 0) {
    const NavigationErrorRecord& nav = s.navigation;
    constexpr double kDegrees = 57.29577951308232;
    out << std::setprecision(3) << "navigation error: position drift rms " << nav.position_rms
        << " m, max " << nav.position_max << " m, final " << nav.final_drift << " m (frame offset "
        << nav.initial_position << " m); heading rms " << std::setprecision(2)
        << nav.heading_rms * kDegrees << " deg, max " << nav.heading_max * kDegrees
        << " deg; velocity rms " << std::setprecision(4) << nav.velocity_rms << " m/s\n";
  }
  out << std::setprecision(1) << "control tick CPU time: median " << s.tick_cpu_median * 1e6
      << " us, p99 " << s.tick_cpu_p99 * 1e6 << " us, max " << s.tick_cpu_max * 1e6 << " us\n";
  if (s.overruns > 0 || s.worst_lateness > 0.0) {
    out << "overruns: " << s.overruns << ", worst lateness " << s.worst_lateness * 1e3
        << " ms (deadline at " << s.worst_lateness_at << " s)\n";
  }
  if (s.realtime) {
    printRealtime(*s.realtime, out);
  }
  for (const LinkRecord& link : s.links) {
    // Counts carried as doubles (JSON numbers): printed whole.
    out << "link " << link.name << " (" << link.wire << "): " << std::setprecision(0)
        << link.packets << " packets, " << link.rejected << " rejected, " << link.foreign
        << " foreign, " << link.dropped << " dropped, " << link.feedback_updates
        << " feedback updates, " << link.late << " late, gap median " << std::setprecision(1)
        << link.median_gap * 1e3 << " ms, max " << link.max_gap * 1e3 << " ms\n";
  }
  out << "outcome: " << s.outcome;
  if (!s.reason.empty()) {
    out << " (" << s.reason << ")";
  }
  out << '\n';
  if (s.recovered) {
    out << "recovery: " << s.abort_cause << '\n';
  }
  out << "log: " << s.log_path << '\n';
  if (s.log_errors > 0) {
    out << "log errors: " << s.log_errors << " (the first: " << s.log_error << ")\n";
  }
  out.flags(flags);
}

}  // namespace uvms::apps
