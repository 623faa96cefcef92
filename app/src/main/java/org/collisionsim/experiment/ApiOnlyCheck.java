package org.collisionsim.experiment;

import java.io.DataInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Enumeration;
import java.util.HashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;
import java.util.jar.JarEntry;
import java.util.jar.JarFile;
import org.collisionsim.api.InputException;

/**
 * Refuses a plug-in jar that uses a class of the simulator outside its protocol API, when the jar is loaded: such a
 * class is not on a plug-in's class path, and would otherwise fail with a {@code NoClassDefFoundError} in the middle
 * of a run. Reads the class files' constant pools and member descriptors (what the JVM links against) rather than
 * loading them. Written by hand, not with a bytecode library: only the constant pool's layout is needed, which the
 * JVM specification (§4.4) fixes, and the engine gains no dependency for it.
 */
final class ApiOnlyCheck {

    static final String API_PACKAGE = "org/collisionsim/api/";
    private static final String SIMULATOR = "org/collisionsim/";

    private ApiOnlyCheck() {
    }

    /** Fails with one line naming the first class of the jar that uses a non-API class, and that class. */
    static void check(Path jar) throws InputException {
        try (JarFile file = new JarFile(jar.toFile())) {
            Set<String> own = new HashSet<>();
            List<JarEntry> classes = new ArrayList<>();
            for (Enumeration<JarEntry> e = file.entries(); e.hasMoreElements(); ) {
                JarEntry entry = e.nextElement();
                if (entry.getName().endsWith(".class") && !entry.getName().contains("module-info")
                        && !entry.getName().startsWith("META-INF/")) {
                    classes.add(entry);
                    own.add(entry.getName().substring(0, entry.getName().length() - ".class".length()));
                }
            }
            classes.sort((a, b) -> a.getName().compareTo(b.getName()));
            for (JarEntry entry : classes) {
                Set<String> used;
                try (InputStream in = file.getInputStream(entry)) {
                    used = referencedClasses(in);
                } catch (IOException | RuntimeException e) {
                    throw new InputException(jar, entry.getName() + ": not a class file (" + e.getMessage() + ")");
                }
                Optional<String> foreign = used.stream()
                        .filter(c -> c.startsWith(SIMULATOR) && !c.startsWith(API_PACKAGE) && !own.contains(c))
                        .findFirst();
                if (foreign.isPresent()) {
                    throw new InputException(jar, entry.getName() + " uses " + foreign.get().replace('/', '.')
                            + ", which is not part of the protocol API (a plug-in may use org.collisionsim.api"
                            + " and the Java platform only)");
                }
            }
        } catch (IOException e) {
            throw new InputException(jar, "not a readable jar: " + e.getMessage());
        }
    }

    /** Every class a class file names: its constant pool's classes and the types of its descriptors. */
    static Set<String> referencedClasses(InputStream classFile) throws IOException {
        DataInputStream in = new DataInputStream(classFile);
        if (in.readInt() != 0xCAFEBABE) {
            throw new IOException("bad magic number");
        }
        in.readUnsignedShort(); // minor version
        in.readUnsignedShort(); // major version
        int count = in.readUnsignedShort();
        String[] utf8 = new String[count];
        List<Integer> classNames = new ArrayList<>();
        List<Integer> descriptors = new ArrayList<>();
        for (int i = 1; i < count; i++) {
            int tag = in.readUnsignedByte();
            switch (tag) {
                case 1 -> utf8[i] = in.readUTF();
                case 7 -> classNames.add(in.readUnsignedShort());
                case 8, 16, 19, 20 -> {
                    int index = in.readUnsignedShort();
                    if (tag == 16) {
                        descriptors.add(index); // MethodType: a method descriptor
                    }
                }
                case 3, 4 -> in.readInt();
                case 5, 6 -> {
                    in.readLong();
                    i++; // a long or double takes two entries
                }
                case 9, 10, 11, 17, 18 -> in.readInt();
                case 12 -> {
                    in.readUnsignedShort();
                    descriptors.add(in.readUnsignedShort());
                }
                case 15 -> {
                    in.readUnsignedByte();
                    in.readUnsignedShort();
                }
                default -> throw new IOException("unknown constant pool tag " + tag);
            }
        }
        in.readUnsignedShort(); // access flags
        in.readUnsignedShort(); // this class
        in.readUnsignedShort(); // super class
        int interfaces = in.readUnsignedShort();
        for (int i = 0; i < interfaces; i++) {
            in.readUnsignedShort();
        }
        for (int members = 0; members < 2; members++) { // fields, then methods
            int n = in.readUnsignedShort();
            for (int i = 0; i < n; i++) {
                in.readUnsignedShort(); // access flags
                in.readUnsignedShort(); // name
                descriptors.add(in.readUnsignedShort());
                int attributes = in.readUnsignedShort();
                for (int a = 0; a < attributes; a++) {
                    in.readUnsignedShort();
                    in.skipNBytes(in.readInt() & 0xFFFFFFFFL);
                }
            }
        }
        Set<String> out = new TreeSet<>();
        for (int index : classNames) {
            String name = utf8[index];
            // an array class is named by its descriptor: "[Lorg/x/Y;"
            if (name.startsWith("[")) {
                typesOf(name, out);
            } else {
                out.add(name);
            }
        }
        for (int index : descriptors) {
            typesOf(utf8[index], out);
        }
        return out;
    }

    /** The class names in a field or method descriptor ("(ILorg/x/Y;)V" names org/x/Y). */
    private static void typesOf(String descriptor, Set<String> out) {
        int at = descriptor.indexOf('L');
        while (at >= 0) {
            int end = descriptor.indexOf(';', at);
            if (end < 0) {
                return;
            }
            out.add(descriptor.substring(at + 1, end));
            at = descriptor.indexOf('L', end);
        }
    }
}
