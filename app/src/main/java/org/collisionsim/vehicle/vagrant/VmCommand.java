package org.collisionsim.vehicle.vagrant;

import java.math.BigDecimal;
import java.net.InetSocketAddress;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.InputException;

/**
 * The command a drone VM runs, from a template with placeholders: {id} (drone id, also its MAVLink system id),
 * {lat} {lon} {alt} {heading} (start), {host} {port} (where MAVLink must be sent by UDP), {speedup}.
 */
public final class VmCommand {

    /**
     * The thesis' command, plus the system id (drones sharing one controller port are told apart by it) and the
     * speed-up (SITL under QEMU without acceleration cannot keep real time).
     */
    public static final String DEFAULT_TEMPLATE = "sim_vehicle.py -v ArduCopter -l {lat},{lon},{alt},{heading}"
            + " --out {host}:{port} --sysid {id} --speedup {speedup}";
    private static final Pattern PLACEHOLDER = Pattern.compile("\\{([a-z]*)}");
    private static final String KNOWN = "{id} {lat} {lon} {alt} {heading} {host} {port} {speedup}";

    private final String template;

    private VmCommand(String template) {
        this.template = template;
    }

    /** Checks the template's placeholders, so a typo is bad input before any VM boots. */
    public static VmCommand parse(String template) throws InputException {
        if (template == null || template.isBlank()) {
            throw new InputException("--vm-command: empty");
        }
        Matcher m = PLACEHOLDER.matcher(template);
        while (m.find()) {
            if (!KNOWN.contains("{" + m.group(1) + "}") || m.group(1).isEmpty()) {
                throw new InputException("--vm-command: unknown placeholder " + m.group() + " (known: " + KNOWN + ")");
            }
        }
        return new VmCommand(template);
    }

    String expand(int droneId, GeoPoint home, double headingDeg, InetSocketAddress controllerUdp, double speedup) {
        Map<String, String> values = new LinkedHashMap<>();
        values.put("id", Integer.toString(droneId));
        values.put("lat", plain(home.latDeg()));
        values.put("lon", plain(home.lonDeg()));
        values.put("alt", plain(home.altM()));
        values.put("heading", plain(((headingDeg % 360) + 360) % 360));
        values.put("host", controllerUdp.getAddress().getHostAddress());
        values.put("port", Integer.toString(controllerUdp.getPort()));
        values.put("speedup", plain(speedup));
        return PLACEHOLDER.matcher(template).replaceAll(r -> Matcher.quoteReplacement(values.get(r.group(1))));
    }

    /** Decimal without exponent or trailing zeros, as SITL's --home wants it. */
    private static String plain(double value) {
        return BigDecimal.valueOf(value).stripTrailingZeros().toPlainString();
    }
}
