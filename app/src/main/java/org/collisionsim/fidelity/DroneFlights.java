package org.collisionsim.fidelity;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mission.Mission;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.mission.Scenario;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;

/**
 * The drones of one run of a scenario as the fidelity tool reads them: per drone id its track in the frame of its
 * mission's start, the mission's waypoints in that frame, its cruise speed, and its phases.
 *
 * @param byId per drone id
 */
public record DroneFlights(Map<Integer, Flight> byId) {

    /**
     * One drone.
     *
     * @param waypoints the mission's start and waypoints, {east, north} around the start
     * @param flightS   its flight time in the run (summary.json)
     */
    public record Flight(FlightTrack track, List<double[]> waypoints, double cruiseMps, double flightS) {

        public FlightPhases phases() {
            return PhaseSplitter.split(track, waypoints, cruiseMps, flightS);
        }
    }

    public DroneFlights {
        byId = Map.copyOf(byId);
    }

    /** The drones of a run read back from its results folder (ResultsReader), with the scenario it flew. */
    public static DroneFlights of(Scenario scenario, RunResult run) {
        Map<Integer, Flight> out = new TreeMap<>();
        for (DroneResult d : run.drones()) {
            Mission m = scenario.mission(d.id());
            GeoPoint origin = m.start();
            List<double[]> wps = new ArrayList<>();
            for (MissionItem item : m.waypoints()) {
                wps.add(FlightTrack.eastNorth(origin, item.position().latDeg(), item.position().lonDeg()));
            }
            out.put(d.id(), new Flight(FlightTrack.of(d.track(), origin), wps, scenario.speedMps(d.id()),
                    d.flightTimeS()));
        }
        return new DroneFlights(out);
    }

    /**
     * Each drone's phases.
     *
     * @throws IllegalArgumentException naming the drone whose track lacks a phase ({@link PhaseSplitter#split})
     */
    public Map<Integer, FlightPhases> phases() {
        Map<Integer, FlightPhases> out = new TreeMap<>();
        byId.forEach((id, f) -> {
            try {
                out.put(id, f.phases());
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException("drone " + id + ": " + e.getMessage(), e);
            }
        });
        return out;
    }
}
