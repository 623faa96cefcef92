package org.collisionsim.vehicle.vagrant;

import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import java.util.Optional;

/** Where and as whom to log into a VM, from {@code vagrant ssh-config}. */
record SshTarget(String host, int port, String user, Path identityFile) {

    /** Reads the first Host block of an OpenSSH client configuration; empty if a needed field is missing. */
    static Optional<SshTarget> parse(String sshConfig) {
        Map<String, String> fields = new HashMap<>();
        boolean inHost = false;
        for (String raw : sshConfig.split("\n")) {
            String line = raw.strip();
            if (line.isEmpty() || line.startsWith("#")) {
                continue;
            }
            String[] kv = line.split("\\s+", 2);
            String key = kv[0].toLowerCase(java.util.Locale.ROOT);
            if (key.equals("host")) {
                if (inHost) {
                    break;
                }
                inHost = true;
                continue;
            }
            if (kv.length == 2) {
                fields.putIfAbsent(key, unquote(kv[1].strip()));
            }
        }
        if (!fields.containsKey("hostname") || !fields.containsKey("user") || !fields.containsKey("identityfile")) {
            return Optional.empty();
        }
        try {
            int port = Integer.parseInt(fields.getOrDefault("port", "22"));
            return Optional.of(new SshTarget(fields.get("hostname"), port, fields.get("user"),
                    Path.of(fields.get("identityfile"))));
        } catch (RuntimeException e) {
            return Optional.empty();
        }
    }

    private static String unquote(String v) {
        return v.length() >= 2 && v.startsWith("\"") && v.endsWith("\"") ? v.substring(1, v.length() - 1) : v;
    }

    @Override
    public String toString() {
        return user + "@" + host + ":" + port;
    }
}
