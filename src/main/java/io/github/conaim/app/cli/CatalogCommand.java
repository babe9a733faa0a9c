package io.github.conaim.app.cli;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import io.github.conaim.piaget.Ability;
import io.github.conaim.piaget.CatalogEntry;
import io.github.conaim.piaget.CatalogMarkdown;
import io.github.conaim.piaget.CatalogQuery;
import io.github.conaim.piaget.CatalogTextTable;
import io.github.conaim.piaget.PiagetCatalog;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.TypeConversionException;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code conaim catalog}: lists the Piagetian sensorimotor experiments of Tables 5.1-5.11, filtered
 * by ability, substage and sensor, as a text table, JSON or Markdown; or regenerates
 * {@code docs/piaget-catalog.md}.
 */
@Command(name = "catalog",
        header = "List the Piagetian sensorimotor experiments (thesis Tables 5.1-5.11).", mixinStandardHelpOptions = true,
        description = {
            "List the Piagetian sensorimotor experiments (thesis Tables 5.1-5.11).",
            "Filters combine. Ability and sensor names match ignoring case, spaces and punctuation, "
                    + "as the thesis name, the short name or the constant (e.g. 'track objects', "
                    + "TRACK_OBJECTS, fears; Vision, tact, microphone)."})
final class CatalogCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--ability", paramLabel = "ABILITY", converter = AbilityConverter.class,
            completionCandidates = AbilityNames.class,
            description = "Only rows of this ability: ${COMPLETION-CANDIDATES} (or the thesis's name).")
    Ability ability;

    @Option(names = "--substage", paramLabel = "N", description = "Only rows of sensorimotor substage N (1..6).")
    Integer substage;

    @Option(names = "--sensor", paramLabel = "SENSOR", description = "Only rows that use this sensor.")
    String sensor;

    @Option(names = "--format", paramLabel = "FORMAT", defaultValue = "TABLE",
            description = "Output format: ${COMPLETION-CANDIDATES} (default ${DEFAULT-VALUE}; any case).")
    Format format;

    @Option(names = "--catalog", paramLabel = "FILE",
            description = "Read this catalog JSON file instead of the bundled one.")
    Path catalogFile;

    @Option(names = "--update-docs", paramLabel = "FILE", arity = "0..1", fallbackValue = CatalogMarkdown.DOC_PATH,
            description = "Write the whole catalog as Markdown to the committed " + CatalogMarkdown.DOC_PATH
                    + " (or to FILE), atomically; takes no filters.")
    Path writeDoc;

    @Option(names = "--write-doc", hidden = true, paramLabel = "FILE", description = "Deprecated: --update-docs FILE.")
    Path legacyWriteDoc;

    /** Output formats. */
    enum Format { TABLE, JSON, MARKDOWN }

    /** The abilities' constants, as {@code --help} lists them. */
    static final class AbilityNames implements Iterable<String> {
        @Override
        public java.util.Iterator<String> iterator() {
            return java.util.Arrays.stream(Ability.values()).map(Ability::name).iterator();
        }
    }

    /** An ability by its thesis name, short name or constant, ignoring case, spaces and punctuation. */
    static final class AbilityConverter implements ITypeConverter<Ability> {
        @Override
        public Ability convert(String text) {
            return Ability.lookup(text).orElseThrow(() -> new TypeConversionException(
                    "unknown ability '" + text + "'; known abilities: " + Ability.knownNames()));
        }
    }

    @Override
    public Integer call() throws IOException {
        Format fmt = format;
        PiagetCatalog catalog = catalogFile == null ? PiagetCatalog.loadDefault() : PiagetCatalog.load(catalogFile);
        PrintWriter out = spec.commandLine().getOut();

        if (legacyWriteDoc != null) {
            CliExceptionHandler.deprecated(spec.commandLine(), "--write-doc FILE", "--update-docs [FILE]");
            if (writeDoc != null) {
                throw new InputException("give --update-docs [FILE] or the deprecated --write-doc FILE, not both");
            }
            writeDoc = legacyWriteDoc;
        }
        if (writeDoc != null) {
            if (ability != null || substage != null || sensor != null
                    || spec.commandLine().getParseResult().hasMatchedOption("--format")) {
                throw new InputException("--update-docs writes the whole catalog as Markdown;"
                        + " do not combine it with --ability, --substage, --sensor or --format");
            }
            CatalogMarkdown.write(catalog, writeDoc);
            out.println("wrote " + writeDoc + " (" + catalog.entries().size() + " rows, "
                    + catalog.tables().size() + " tables)");
            out.flush();
            return ConaimCli.EXIT_OK;
        }

        CatalogQuery query = query(catalog);
        List<CatalogEntry> rows = catalog.find(query);
        switch (fmt) {
            case JSON -> out.println(json(rows));
            case MARKDOWN -> out.print(CatalogMarkdown.render(catalog, rows));
            default -> {
                out.print(CatalogTextTable.render(rows));
                out.println(rows.size() + " of " + catalog.entries().size() + " rows");
            }
        }
        out.flush();
        return ConaimCli.EXIT_OK;
    }

    private CatalogQuery query(PiagetCatalog catalog) {
        CatalogQuery q = CatalogQuery.all();
        if (ability != null) {
            q = q.ability(ability);
        }
        if (substage != null) {
            if (substage < CatalogEntry.MIN_SUBSTAGE || substage > CatalogEntry.MAX_SUBSTAGE) {
                throw new InputException("--substage: must be a sensorimotor substage in "
                        + CatalogEntry.MIN_SUBSTAGE + ".." + CatalogEntry.MAX_SUBSTAGE + ", got " + substage);
            }
            q = q.substage(substage);
        }
        if (sensor != null) {
            String s = catalog.findSensor(sensor).orElseThrow(() -> new InputException(
                    "--sensor: unknown sensor '" + sensor + "'; known sensors: "
                            + String.join(", ", catalog.sensors())));
            q = q.sensor(s);
        }
        return q;
    }

    private static String json(List<CatalogEntry> rows) throws JsonProcessingException {
        return new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT).writeValueAsString(rows);
    }
}
