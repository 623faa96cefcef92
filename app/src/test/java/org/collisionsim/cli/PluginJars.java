package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.OutputStream;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.jar.JarEntry;
import java.util.jar.JarOutputStream;
import java.util.stream.Stream;
import javax.tools.JavaCompiler;
import javax.tools.ToolProvider;

/** Builds a protocol plug-in jar from Java source, as a researcher's build would: compile, jar, service entry. */
public final class PluginJars {

    private PluginJars() {
    }

    /**
     * Compiles {@code source} (one public class, in package {@code pkg}, implementing ProtocolFactory) against
     * the program's classes and jars it with its META-INF/services entry.
     */
    public static Path build(Path dir, String pkg, String className, String source) throws IOException {
        Path src = dir.resolve("src").resolve(pkg.replace('.', '/')).resolve(className + ".java");
        Path classes = dir.resolve("classes");
        Files.createDirectories(src.getParent());
        Files.createDirectories(classes);
        Files.writeString(src, source);
        JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        StringWriter errors = new StringWriter();
        boolean ok = javac.getTask(errors, null, null, List.of("-d", classes.toString(), "-classpath",
                System.getProperty("java.class.path"), "--release", "17"), null,
                javac.getStandardFileManager(null, null, null).getJavaFileObjects(src)).call();
        assertThat(ok).as("the plug-in compiles: %s", errors).isTrue();
        Path jar = dir.resolve(className.toLowerCase() + ".jar");
        try (JarOutputStream out = new JarOutputStream(Files.newOutputStream(jar));
             Stream<Path> files = Files.walk(classes)) {
            for (Path f : files.filter(Files::isRegularFile).toList()) {
                add(out, classes.relativize(f).toString().replace('\\', '/'), Files.readAllBytes(f));
            }
            add(out, "META-INF/services/org.collisionsim.api.ProtocolFactory",
                    (pkg + "." + className + "\n").getBytes());
        }
        return jar;
    }

    private static void add(JarOutputStream out, String name, byte[] bytes) throws IOException {
        out.putNextEntry(new JarEntry(name));
        OutputStream o = out;
        o.write(bytes);
        out.closeEntry();
    }
}
