package org.collisionsim.gui;

import java.io.File;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.prefs.BackingStoreException;
import java.util.prefs.Preferences;
import org.collisionsim.protocol.thesis.ProtocolConfig;
import org.collisionsim.protocol.thesis.ProtocolConfigLoader;

/**
 * What the configuration dialog (fig. 3) and the protocol dialog (fig. 26) hold, as typed: text, so that a value
 * being typed can be invalid. {@link SettingsCheck} turns it into a run. Remembered between starts in a
 * {@link Preferences} node.
 *
 * @param backend        "emulated", "sitl" or "vagrant"
 * @param missionFiles   mission files picked one by one; empty to use {@code scenarioFolder}
 * @param speedsFile     the speeds file of {@code missionFiles} (unused with a folder)
 * @param drones         how many drones fly (1..the scenario's); blank for all of them
 * @param link           "unrestricted", "fixed", "80211a", or a shared channel ("csma", "csma:logdistance",
 *                       "ns3"); {@code fixedRangeM} is the range of "fixed"
 * @param tileUrl        XYZ tile server template ({z}, {x}, {y}); blank for the plain grid
 * @param host           the controller's MAVLink UDP address (--host-ip), where SITL and the VMs send to
 * @param port           its port (--port; 0: any free port)
 * @param protocol       the plug-in's and the medium's keys, as typed
 * @param automatic      take off and start the test by themselves
 * @param protocolName   the protocol plug-in flown with the protocol on ({@code collisionsim protocols})
 */
public record DesktopSettings(String backend, String sitlBinary, String vmFolder, String scenarioFolder,
                              List<String> missionFiles, String speedsFile, String drones, String host, String port,
                              String refreshMs, String minRedrawPx, boolean protocolOn, String link,
                              String fixedRangeM, String minAltitudeM, String speedup, String seed, String tileUrl,
                              Map<String, String> protocol, boolean automatic, String protocolName) {

    public static final String OSM_TEMPLATE = "https://tile.openstreetmap.org/{z}/{x}/{y}.png";

    public DesktopSettings {
        missionFiles = List.copyOf(missionFiles);
        protocol = Map.copyOf(protocol);
    }

    public static DesktopSettings defaults() {
        return new DesktopSettings("emulated", "", "", "missions/thesis/2-head-on", List.of(), "", "2", "127.0.0.1",
                "0", "100", "1", true, "80211a", "100", "5", "10", "1", OSM_TEMPLATE,
                ProtocolConfigLoader.toProperties(ProtocolConfig.defaults()), false, "thesis");
    }

    /** The scenario in {@code folder}; another scenario than this one flies all of its drones. */
    public DesktopSettings withScenarioFolder(String folder) {
        String n = missionFiles.isEmpty() && folder.equals(scenarioFolder) ? drones : "";
        return new DesktopSettings(backend, sitlBinary, vmFolder, folder, List.of(), speedsFile, n, host, port,
                refreshMs, minRedrawPx, protocolOn, link, fixedRangeM, minAltitudeM, speedup, seed, tileUrl, protocol,
                automatic, protocolName);
    }

    public DesktopSettings withProtocol(Map<String, String> values) {
        return new DesktopSettings(backend, sitlBinary, vmFolder, scenarioFolder, missionFiles, speedsFile, drones,
                host, port, refreshMs, minRedrawPx, protocolOn, link, fixedRangeM, minAltitudeM, speedup, seed,
                tileUrl, values, automatic, protocolName);
    }

    /** The number of drones as chosen in the configuration window. */
    public DesktopSettings withDrones(String chosen) {
        return new DesktopSettings(backend, sitlBinary, vmFolder, scenarioFolder, missionFiles, speedsFile, chosen,
                host, port, refreshMs, minRedrawPx, protocolOn, link, fixedRangeM, minAltitudeM, speedup, seed,
                tileUrl, protocol, automatic, protocolName);
    }

    /** The speed-up as typed in the configuration window. */
    public DesktopSettings withSpeedup(String typed) {
        return new DesktopSettings(backend, sitlBinary, vmFolder, scenarioFolder, missionFiles, speedsFile, drones,
                host, port, refreshMs, minRedrawPx, protocolOn, link, fixedRangeM, minAltitudeM, typed, seed,
                tileUrl, protocol, automatic, protocolName);
    }

    public DesktopSettings withAutomatic(boolean on) {
        return new DesktopSettings(backend, sitlBinary, vmFolder, scenarioFolder, missionFiles, speedsFile, drones,
                host, port, refreshMs, minRedrawPx, protocolOn, link, fixedRangeM, minAltitudeM, speedup, seed,
                tileUrl, protocol, on, protocolName);
    }

    /** The --link option this stands for. */
    public String linkOption() {
        return "fixed".equals(link) ? "fixed:" + fixedRangeM.strip() : link;
    }

    public List<Path> missionPaths() {
        return missionFiles.stream().map(Path::of).toList();
    }

    public void save(Preferences p) {
        p.put("backend", backend);
        p.put("sitlBinary", sitlBinary);
        p.put("vmFolder", vmFolder);
        p.put("scenarioFolder", scenarioFolder);
        p.put("missionFiles", String.join(File.pathSeparator, missionFiles));
        p.put("speedsFile", speedsFile);
        p.put("drones", drones);
        p.put("host", host);
        p.put("port", port);
        p.put("refreshMs", refreshMs);
        p.put("minRedrawPx", minRedrawPx);
        p.putBoolean("protocolOn", protocolOn);
        p.put("link", link);
        p.put("fixedRangeM", fixedRangeM);
        p.put("minAltitudeM", minAltitudeM);
        p.put("speedup", speedup);
        p.put("seed", seed);
        p.put("tileUrl", tileUrl);
        p.putBoolean("automatic", automatic);
        p.put("protocolName", protocolName);
        protocol.forEach((k, v) -> p.put("protocol." + k, v));
    }

    /** The remembered values; a value never saved keeps its default. */
    public static DesktopSettings load(Preferences p) {
        DesktopSettings d = defaults();
        String files = p.get("missionFiles", "");
        Map<String, String> protocol = new LinkedHashMap<>();
        d.protocol().forEach((k, v) -> protocol.put(k, p.get("protocol." + k, v)));
        try {
            for (String key : p.keys()) {
                if (key.startsWith("protocol.")) {
                    protocol.put(key.substring("protocol.".length()), p.get(key, ""));
                }
            }
        } catch (BackingStoreException e) {
            // the thesis' keys and the defaults then, as with nothing remembered
        }
        return new DesktopSettings(p.get("backend", d.backend()), p.get("sitlBinary", d.sitlBinary()),
                p.get("vmFolder", d.vmFolder()), p.get("scenarioFolder", d.scenarioFolder()),
                files.isEmpty() ? List.of() : new ArrayList<>(Arrays.asList(files.split(File.pathSeparator))),
                p.get("speedsFile", d.speedsFile()), p.get("drones", d.drones()), p.get("host", d.host()),
                p.get("port", d.port()), p.get("refreshMs", d.refreshMs()), p.get("minRedrawPx", d.minRedrawPx()),
                p.getBoolean("protocolOn", d.protocolOn()), p.get("link", d.link()),
                p.get("fixedRangeM", d.fixedRangeM()), p.get("minAltitudeM", d.minAltitudeM()),
                p.get("speedup", d.speedup()), p.get("seed", d.seed()), p.get("tileUrl", d.tileUrl()), protocol,
                p.getBoolean("automatic", d.automatic()), p.get("protocolName", d.protocolName()));
    }
}
