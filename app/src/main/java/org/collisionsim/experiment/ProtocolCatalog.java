package org.collisionsim.experiment;

import java.io.IOException;
import java.net.MalformedURLException;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.ServiceConfigurationError;
import java.util.ServiceLoader;
import java.util.stream.Stream;
import org.collisionsim.api.InputException;
import org.collisionsim.api.Protocol;
import org.collisionsim.api.ProtocolFactory;

/**
 * The protocol plug-ins a run may pick: the program's own and those of the given jars, found with
 * {@link ServiceLoader}. A jar's classes see the protocol API ({@code org.collisionsim.api}) and the Java platform
 * only: the engine's classes are not on their class path, and a jar that uses one is refused when it loads.
 */
public final class ProtocolCatalog {

    /** The names the README's commands used before there were plug-ins. */
    private static final Map<String, String> ALIASES = Map.of("on", "thesis", "off", "none");
    /** What a plug-in jar may load from the program: the API. */
    private static final String VISIBLE = ApiOnlyCheck.API_PACKAGE.replace('/', '.');

    /** Each factory, and where it came from ("built in" or its jar). */
    private final Map<String, ProtocolFactory> byName = new LinkedHashMap<>();
    private final Map<String, String> origins = new LinkedHashMap<>();

    private ProtocolCatalog() {
    }

    /** The program's plug-ins only. */
    public static ProtocolCatalog builtIn() {
        try {
            return load(List.of());
        } catch (InputException e) {
            throw new IllegalStateException("the program's own plug-ins clash: " + e.getMessage(), e);
        }
    }

    /** The program's plug-ins and those of {@code jars} (the options' and the {@code protocols/} folder's). */
    public static ProtocolCatalog load(List<Path> jars) throws InputException {
        ProtocolCatalog c = new ProtocolCatalog();
        c.addAll(ServiceLoader.load(ProtocolFactory.class, ProtocolCatalog.class.getClassLoader()), "built in");
        for (Path jar : jars) {
            if (!Files.isRegularFile(jar) || !Files.isReadable(jar)) {
                throw new InputException("--protocol-jar: no readable file " + jar);
            }
            ApiOnlyCheck.check(jar);
            URLClassLoader loader;
            try {
                loader = new URLClassLoader(new URL[] {jar.toUri().toURL()}, new ApiOnly());
            } catch (MalformedURLException e) {
                throw new InputException("--protocol-jar: " + jar + ": " + e.getMessage());
            }
            int before = c.byName.size();
            c.addAll(ServiceLoader.load(ProtocolFactory.class, loader), jar.toString());
            if (c.byName.size() == before) {
                throw new InputException(jar, "no protocol in it (META-INF/services/"
                        + ProtocolFactory.class.getName() + " lists none)");
            }
        }
        return c;
    }

    /** Every jar of {@code folder} ({@code protocols/} beside the program), by name; none when it does not exist. */
    public static List<Path> jarsIn(Path folder) throws InputException {
        if (!Files.isDirectory(folder)) {
            return List.of();
        }
        try (Stream<Path> files = Files.list(folder)) {
            return files.filter(f -> f.getFileName().toString().endsWith(".jar")).sorted().toList();
        } catch (IOException e) {
            throw new InputException(folder, "cannot list: " + e.getMessage());
        }
    }

    private void addAll(ServiceLoader<ProtocolFactory> loader, String origin) throws InputException {
        try {
            for (ProtocolFactory f : loader) {
                String name = f.name();
                if (name == null || !name.matches("[a-z0-9][a-z0-9-]*")) {
                    throw new InputException(origin + ": protocol " + f.getClass().getName() + " has a bad name '"
                            + name + "' (lower case letters, digits and dashes)");
                }
                if (byName.containsKey(name) || ALIASES.containsKey(name)) {
                    throw new InputException(origin + ": a protocol named '" + name + "' is already "
                            + (ALIASES.containsKey(name) ? "an alias" : "in " + origins.get(name)));
                }
                byName.put(name, f);
                origins.put(name, origin);
            }
        } catch (ServiceConfigurationError | LinkageError | RuntimeException e) {
            throw new InputException(origin + ": cannot load its protocol: " + e);
        }
    }

    /** Every plug-in, by name. */
    public List<ProtocolFactory> factories() {
        List<ProtocolFactory> out = new ArrayList<>(byName.values());
        out.sort(Comparator.comparing(ProtocolFactory::name));
        return out;
    }

    /** "built in", or the jar it came from. */
    public String origin(ProtocolFactory f) {
        return origins.get(f.name());
    }

    /**
     * The plug-in named {@code name} configured from {@code file} (null: its defaults); a plug-in that fails at
     * it other than by an InputException is reported in one line too.
     */
    public Protocol configure(String name, Path file) throws InputException {
        ProtocolFactory f = find(name);
        try {
            return f.configure(file);
        } catch (RuntimeException | LinkageError e) {
            throw new InputException("--protocol " + f.name() + ": the plug-in failed to read its configuration: " + e);
        }
    }

    /** The plug-in named {@code name} (or an alias of it: on, off). */
    public ProtocolFactory find(String name) throws InputException {
        ProtocolFactory f = byName.get(ALIASES.getOrDefault(name, name));
        if (f == null) {
            throw new InputException("--protocol: unknown protocol '" + name + "' (known: "
                    + String.join(", ", byName.keySet()) + "; see 'collisionsim protocols')");
        }
        return f;
    }

    /** A plug-in jar's parent: the platform, and of the program only what {@link #VISIBLE} names. */
    private static final class ApiOnly extends ClassLoader {

        private final ClassLoader program = ProtocolCatalog.class.getClassLoader();

        ApiOnly() {
            super("collisionsim-api", ClassLoader.getPlatformClassLoader());
        }

        @Override
        protected Class<?> loadClass(String name, boolean resolve) throws ClassNotFoundException {
            return name.startsWith(VISIBLE) ? program.loadClass(name) : super.loadClass(name, resolve);
        }
    }
}
