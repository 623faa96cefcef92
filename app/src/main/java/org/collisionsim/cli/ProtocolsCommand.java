package org.collisionsim.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.collisionsim.experiment.ProtocolCatalog;
import org.collisionsim.api.Parameter;
import org.collisionsim.api.Parameters;
import org.collisionsim.api.ProtocolFactory;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code collisionsim protocols}: the protocol plug-ins a run may pick, with their parameters. */
@Command(name = "protocols", mixinStandardHelpOptions = true,
        description = "List the protocol plug-ins (built in, in protocols/ and in the --protocol-jar files), each "
                + "with a one-line description and its parameters.")
final class ProtocolsCommand implements Callable<Integer> {

    @Option(names = "--protocol-jar", paramLabel = "FILE", description = "A jar of protocol plug-ins (repeatable).")
    List<Path> protocolJars = new ArrayList<>();

    @Spec
    CommandSpec command;

    @Override
    public Integer call() throws Exception {
        ProtocolCatalog catalog = ProtocolCatalog.load(FlightOptions.plugins(protocolJars));
        for (ProtocolFactory f : catalog.factories()) {
            System.out.printf(Locale.ROOT, "%s - %s (%s)%n", f.name(), f.description(), catalog.origin(f));
            print(f.parameters());
            System.out.println();
        }
        System.out.println("Every protocol's file may also set the collision check's keys:");
        print(Parameters.MEDIUM);
        System.out.println("\nPick one with --protocol NAME (on = thesis, off = none), set its parameters with "
                + "--protocol-config FILE.");
        System.out.flush();
        FlightOptions.warn(catalog.warnings(), command.commandLine().getErr());
        return 0;
    }

    private static void print(List<Parameter> parameters) {
        for (Parameter p : parameters) {
            System.out.printf(Locale.ROOT, "    %-26s %-10s %-7s %-12s %s%n", p.key(), p.defaultValue(),
                    p.unit().isEmpty() ? "-" : p.unit(), p.range(), p.description());
        }
    }
}
