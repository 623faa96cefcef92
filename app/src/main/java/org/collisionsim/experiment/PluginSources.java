package org.collisionsim.experiment;

import java.nio.file.Path;
import java.util.List;

/**
 * Where a catalog's plug-in jars come from: a folder of jars dropped in ({@code protocols/} beside the program),
 * where a broken one is skipped with a warning so that it cannot stop the runs that do not need it; and the jars
 * named one by one ({@code --protocol-jar}), where a broken one is refused: the user asked for it.
 *
 * @param folder the folder of jars, or null for none (it need not exist)
 * @param jars   the jars named one by one
 */
public record PluginSources(Path folder, List<Path> jars) {

    public PluginSources {
        jars = List.copyOf(jars);
    }

    /** No jar: the program's own plug-ins only. */
    public static final PluginSources NONE = new PluginSources(null, List.of());

    /** Only jars named one by one (a battery's plan lists the jars that loaded). */
    public static PluginSources only(List<Path> jars) {
        return new PluginSources(null, jars);
    }
}
