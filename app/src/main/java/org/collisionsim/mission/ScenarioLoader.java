package org.collisionsim.mission;

import org.collisionsim.api.InputException;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Optional;
import java.util.stream.Collectors;
import java.util.stream.Stream;

/**
 * Reads a scenario folder (SPEC §4): the missions and the speeds of one test.
 * <ul>
 * <li>Missions: either {@value #KML_FILE} (or the folder's only {@code *.kml}), each of its LineString
 *     Placemarks one drone, or one or more {@code *.waypoints} / {@code *.plan} files, one drone each, in
 *     natural file-name order ({@code drone2} before {@code drone10}). Both kinds in one folder is an error.</li>
 * <li>Speeds: {@value #SPEEDS_FILE}, one per drone in the same order.</li>
 * </ul>
 * Drone ids are 1..N in mission order. Stateless apart from its readers; thread-safe.
 */
public final class ScenarioLoader {

    public static final String KML_FILE = "mission.kml";
    public static final String SPEEDS_FILE = "speeds.txt";

    private final KmlReader kmlReader;
    private final QgcWplReader wplReader;
    private final QgcPlanReader planReader;
    private final SpeedsReader speedsReader;

    public ScenarioLoader() {
        this(new KmlReader(), new QgcWplReader(), new QgcPlanReader(), new SpeedsReader());
    }

    public ScenarioLoader(KmlReader kmlReader, QgcWplReader wplReader, QgcPlanReader planReader,
                          SpeedsReader speedsReader) {
        this.kmlReader = kmlReader;
        this.wplReader = wplReader;
        this.planReader = planReader;
        this.speedsReader = speedsReader;
    }

    /**
     * @param folder           the scenario folder
     * @param minAltitudeM     minimum flight altitude (SPEC §4: 5 m)
     * @param dronesRequested  how many drones to fly (the first ones), or null for one per mission
     * @throws InputException  for any fault in the folder or its files, naming file and line
     */
    public Scenario load(Path folder, double minAltitudeM, Integer dronesRequested) throws InputException {
        if (!Files.exists(folder)) {
            throw new InputException(folder, "scenario folder not found");
        }
        if (!Files.isDirectory(folder)) {
            throw new InputException(folder, "not a folder: a scenario is a folder with " + KML_FILE
                    + " (or *.waypoints / *.plan files) and " + SPEEDS_FILE);
        }
        List<Path> files = missionFiles(folder);
        Path name = folder.toAbsolutePath().normalize().getFileName();
        return load(name == null ? folder.toString() : name.toString(), folder, files,
                folder.resolve(SPEEDS_FILE), minAltitudeM, dronesRequested);
    }

    /**
     * A scenario from files chosen one by one (the thesis' dialog: one KML, or a group of waypoint files, and a
     * speeds file). The missions are those of the files in the order given.
     */
    public Scenario load(String name, Path folder, List<Path> missionFiles, Path speedsFile, double minAltitudeM,
                         Integer dronesRequested) throws InputException {
        List<Mission> missions = new ArrayList<>();
        for (Path f : missionFiles) {
            missions.addAll(readMissions(f, minAltitudeM));
        }
        if (missions.isEmpty()) {
            throw new InputException(folder, "no mission file");
        }
        int drones = dronesRequested == null ? missions.size() : dronesRequested;
        if (drones < 1) {
            throw new InputException("the number of drones must be at least 1, not " + drones);
        }
        if (drones > missions.size()) {
            throw new InputException(folder, drones + " drones asked for, but only " + missions.size()
                    + (missions.size() == 1 ? " mission is" : " missions are") + " available");
        }
        List<Double> speeds = speedsReader.read(speedsFile);
        if (speeds.size() < drones) {
            throw new InputException(speedsFile, "only " + speeds.size() + (speeds.size() == 1 ? " speed" : " speeds")
                    + " for " + drones + " drones: one line per drone expected");
        }
        return new Scenario(name, folder, missions.subList(0, drones), speeds.subList(0, drones));
    }

    /** The missions of one file, read by the reader its extension names. */
    public List<Mission> readMissions(Path file, double minAltitudeM) throws InputException {
        Optional<MissionFormat> format = MissionFormat.of(file);
        if (format.isEmpty()) {
            throw new InputException(file, "not a mission file: expected .kml, .waypoints or .plan");
        }
        return reader(format.get()).read(file, minAltitudeM);
    }

    public MissionReader reader(MissionFormat format) {
        return switch (format) {
            case KML -> kmlReader;
            case QGC_WPL -> wplReader;
            case QGC_PLAN -> planReader;
        };
    }

    private static List<Path> missionFiles(Path folder) throws InputException {
        List<Path> kml;
        List<Path> waypoints;
        try (Stream<Path> list = Files.list(folder)) {
            List<Path> files = list.filter(Files::isRegularFile).sorted(NATURAL_ORDER).toList();
            kml = files.stream().filter(f -> MissionFormat.of(f).orElse(null) == MissionFormat.KML).toList();
            waypoints = files.stream().filter(f -> {
                MissionFormat m = MissionFormat.of(f).orElse(null);
                return m == MissionFormat.QGC_WPL || m == MissionFormat.QGC_PLAN;
            }).toList();
        } catch (IOException e) {
            throw new InputException(folder, "cannot list the folder: " + e.getMessage());
        }
        if (!kml.isEmpty() && !waypoints.isEmpty()) {
            throw new InputException(folder, "both KML (" + names(kml) + ") and waypoint files (" + names(waypoints)
                    + "): keep one kind per scenario");
        }
        if (!waypoints.isEmpty()) {
            return waypoints;
        }
        Path main = folder.resolve(KML_FILE);
        if (Files.isRegularFile(main)) {
            return List.of(main);
        }
        if (kml.size() > 1) {
            throw new InputException(folder, "several KML files (" + names(kml) + "): name the one to fly "
                    + KML_FILE);
        }
        if (kml.isEmpty()) {
            throw new InputException(folder, "no mission file: expected " + KML_FILE
                    + ", one *.kml, or *.waypoints / *.plan files");
        }
        return kml;
    }

    private static String names(List<Path> files) {
        return files.stream().map(f -> f.getFileName().toString()).collect(Collectors.joining(", "));
    }

    /** File names with runs of digits compared as numbers, so drone2 comes before drone10. */
    static final Comparator<Path> NATURAL_ORDER = (a, b) -> compareNatural(
            a.getFileName().toString(), b.getFileName().toString());

    private static int compareNatural(String a, String b) {
        int i = 0;
        int j = 0;
        while (i < a.length() && j < b.length()) {
            char ca = a.charAt(i);
            char cb = b.charAt(j);
            if (Character.isDigit(ca) && Character.isDigit(cb)) {
                int ei = digitsEnd(a, i);
                int ej = digitsEnd(b, j);
                String na = a.substring(i, ei).replaceFirst("^0+(?=.)", "");
                String nb = b.substring(j, ej).replaceFirst("^0+(?=.)", "");
                int c = na.length() != nb.length() ? Integer.compare(na.length(), nb.length()) : na.compareTo(nb);
                if (c != 0) {
                    return c;
                }
                i = ei;
                j = ej;
            } else {
                if (ca != cb) {
                    return Character.compare(ca, cb);
                }
                i++;
                j++;
            }
        }
        int c = Integer.compare(a.length() - i, b.length() - j);
        return c != 0 ? c : a.compareTo(b);
    }

    private static int digitsEnd(String s, int from) {
        int k = from;
        while (k < s.length() && Character.isDigit(s.charAt(k))) {
            k++;
        }
        return k;
    }
}
