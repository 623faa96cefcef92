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
 * only: the engine's classes are not on their class path, and a jar that uses one is refused when it loads; so is
 * a plug-in whose parameter defaults no file could hold ({@link ParameterDefaults}). A jar is taken whole or not at
 * all. A broken jar of the protocols folder is skipped, with one line in {@link #warnings()}; a broken jar named
 * on its own is refused.
 */
public final class ProtocolCatalog {

    /** The names the README's commands used before there were plug-ins. */
    private static final Map<String, String> ALIASES = Map.of("on", "thesis", "off", "none");
    /** What a plug-in jar may load from the program: the API. */
    private static final String VISIBLE = ApiOnlyCheck.API_PACKAGE.replace('/', '.');
    private static final String BUILT_IN = "built in";

    /** Each factory, and where it came from ("built in" or its jar). */
    private final Map<String, ProtocolFactory> byName = new LinkedHashMap<>();
    private final Map<String, String> origins = new LinkedHashMap<>();
    /** The jars whose plug-ins it holds, in load order. */
    private final List<Path> jars = new ArrayList<>();
    /** One line per jar of the folder that was skipped, saying why. */
    private final List<String> warnings = new ArrayList<>();

    private ProtocolCatalog() {
    }

    /** The program's plug-ins only. */
    public static ProtocolCatalog builtIn() {
        try {
            return load(PluginSources.NONE);
        } catch (InputException e) {
            throw new IllegalStateException("the program's own plug-ins are broken: " + e.getMessage(), e);
        }
    }

    /**
     * The program's plug-ins, those of the jars named one by one (a broken one is an InputException naming it), then
     * those of the folder's jars (a broken one is skipped: {@link #warnings()}; one also named on its own is
     * loaded once).
     */
    public static ProtocolCatalog load(PluginSources sources) throws InputException {
        ProtocolCatalog c = new ProtocolCatalog();
        c.add(ServiceLoader.load(ProtocolFactory.class, ProtocolCatalog.class.getClassLoader()), BUILT_IN);
        for (Path jar : sources.jars()) {
            if (!Files.isRegularFile(jar) || !Files.isReadable(jar)) {
                throw new InputException("--protocol-jar: no readable file " + jar);
            }
            c.add(jar);
        }
        if (sources.folder() == null) {
            return c;
        }
        List<Path> named = sources.jars().stream().map(ProtocolCatalog::same).toList();
        try {
            for (Path jar : jarsIn(sources.folder())) {
                if (named.contains(same(jar))) {
                    continue;
                }
                try {
                    c.add(jar);
                } catch (InputException e) {
                    c.warnings.add(e.getMessage() + "; skipped (a jar of the protocols folder)");
                }
            }
        } catch (InputException e) {
            c.warnings.add(e.getMessage() + "; its plug-ins skipped");
        }
        return c;
    }

    /** Where a jar is, however a path names it: a jar named on its own and found in the folder is one. */
    private static Path same(Path jar) {
        return jar.toAbsolutePath().normalize();
    }

    /** Every jar of {@code folder} ({@code protocols/} beside the program), by name; none when it does not exist. */
    private static List<Path> jarsIn(Path folder) throws InputException {
        if (!Files.isDirectory(folder)) {
            return List.of();
        }
        try (Stream<Path> files = Files.list(folder)) {
            return files.filter(f -> f.getFileName().toString().endsWith(".jar")).sorted().toList();
        } catch (IOException e) {
            throw new InputException(folder, "cannot list: " + e.getMessage());
        }
    }

    /** The plug-ins of one jar, all of them or none. */
    private void add(Path jar) throws InputException {
        ApiOnlyCheck.check(jar); // which reads it as a jar first: a file that is none is named there
        URLClassLoader loader;
        try {
            loader = new URLClassLoader(new URL[] {jar.toUri().toURL()}, new ApiOnly());
        } catch (MalformedURLException e) {
            throw new InputException(jar, e.getMessage());
        }
        try {
            if (add(ServiceLoader.load(ProtocolFactory.class, loader), jar.toString()) == 0) {
                throw new InputException(jar, "no protocol in it (META-INF/services/"
                        + ProtocolFactory.class.getName() + " lists none)");
            }
            jars.add(jar);
        } catch (InputException e) {
            close(loader);
            throw e;
        }
    }

    /** A jar refused: its classes are not needed, nor its file held open. */
    private static void close(URLClassLoader loader) {
        try {
            loader.close();
        } catch (IOException ignored) {
            // the refusal is what the user hears about
        }
    }

    /** Adds every factory of {@code loader}, or none when one is bad; how many. */
    private int add(ServiceLoader<ProtocolFactory> loader, String origin) throws InputException {
        Map<String, ProtocolFactory> found = new LinkedHashMap<>();
        try {
            for (ProtocolFactory f : loader) {
                String name = f.name();
                if (name == null || !name.matches("[a-z0-9][a-z0-9-]*")) {
                    throw new InputException(origin + ": protocol " + f.getClass().getName() + " has a bad name '"
                            + name + "' (lower case letters, digits and dashes)");
                }
                if (ALIASES.containsKey(name)) {
                    throw new InputException(origin + ": a protocol named '" + name + "' is already an alias");
                }
                String before = found.containsKey(name) ? origin : origins.get(name);
                if (before != null) {
                    throw new InputException(origin + ": a protocol named '" + name + "' is already "
                            + (BUILT_IN.equals(before) ? BUILT_IN : "in " + before));
                }
                String bad = ParameterDefaults.problem(f.parameters());
                if (bad != null) {
                    throw new InputException(origin + ": protocol " + name + ": " + bad);
                }
                found.put(name, f);
            }
        } catch (ServiceConfigurationError | LinkageError | RuntimeException e) {
            throw new InputException(origin + ": cannot load its protocol: " + e);
        }
        found.forEach((name, f) -> {
            byName.put(name, f);
            origins.put(name, origin);
        });
        return found.size();
    }

    /** One line per broken jar of the protocols folder, skipped: the runs' warnings, said on standard error. */
    public List<String> warnings() {
        return List.copyOf(warnings);
    }

    /** The jars whose plug-ins it holds (what a battery's runs load again, on any node). */
    public List<Path> jars() {
        return List.copyOf(jars);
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
            throw new InputException("--protocol " + f.name() + ": the plug-in failed to read "
                    + (file == null ? "its defaults" : file) + ": " + e);
        }
    }

    /** The plug-in named {@code name} (or an alias of it: on, off). */
    public ProtocolFactory find(String name) throws InputException {
        ProtocolFactory f = byName.get(ALIASES.getOrDefault(name, name));
        if (f == null) {
            // it may be in a jar that was skipped: then that jar is the news
            throw new InputException("--protocol: unknown protocol '" + name + "' (known: "
                    + String.join(", ", byName.keySet()) + "; see 'collisionsim protocols')"
                    + (warnings.isEmpty() ? "" : "; not loaded: " + String.join("; ", warnings)));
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
