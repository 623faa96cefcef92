package org.collisionsim.mission;

import org.collisionsim.api.InputException;
import org.collisionsim.api.TextFiles;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

/**
 * Reads a QGroundControl plan ({@code .plan}, JSON): one mission per file, from {@code mission.items}.
 * <ul>
 * <li>{@code SimpleItem}: {@code command}, {@code frame}, {@code params} (7 values: p1..p4, latitude,
 *     longitude, altitude; QGroundControl writes NaN as {@code null}) and {@code autoContinue}.</li>
 * <li>{@code ComplexItem} (survey, corridor scan, ...): its generated {@code TransectStyleComplexItem.Items}
 *     are flown as simple items; a complex item without them is refused as unsupported.</li>
 * </ul>
 * {@code mission.plannedHomePosition} is home, not an item. A plan marks no item current, so the mission starts
 * at its first item with a position; items before it (typically TAKEOFF) are dropped and positional items below
 * the minimum flight altitude are raised to it, as in {@link QgcWplReader}. The mission is named after the
 * file, without extension.
 */
public final class QgcPlanReader implements MissionReader {

    private final JsonFactory json = new JsonFactory();

    @Override
    public List<Mission> read(Path file, double minAltitudeM) throws InputException {
        TextFiles.requireFile(file);
        Tree tree = parse(file);
        JsonNode mission = tree.root.path("mission");
        JsonNode items = mission.path("items");
        if (!items.isArray()) {
            throw new InputException(file, tree.line(mission.isMissingNode() ? tree.root : mission),
                    "not a QGroundControl plan: no mission.items list");
        }
        List<QgcMissionRules.Item> out = new ArrayList<>();
        for (JsonNode item : items) {
            String type = item.path("type").asText("");
            if (type.equals("SimpleItem")) {
                out.add(simple(file, tree, item));
            } else if (type.equals("ComplexItem")) {
                JsonNode inner = item.path("TransectStyleComplexItem").path("Items");
                if (!inner.isArray()) {
                    throw new InputException(file, tree.line(item), "ComplexItem '"
                            + item.path("complexItemType").asText("?") + "' without TransectStyleComplexItem.Items"
                            + " is not supported");
                }
                for (JsonNode sub : inner) {
                    out.add(simple(file, tree, sub));
                }
            } else {
                throw new InputException(file, tree.line(item), "unknown item type '" + type + "'");
            }
        }
        return List.of(QgcMissionRules.mission(file, InputFiles.baseName(file), out, minAltitudeM));
    }

    private static QgcMissionRules.Item simple(Path file, Tree tree, JsonNode item) throws InputException {
        int line = tree.line(item);
        if (!item.path("type").asText("").equals("SimpleItem")) {
            throw new InputException(file, line, "expected a SimpleItem");
        }
        JsonNode command = item.path("command");
        if (!command.isIntegralNumber()) {
            throw new InputException(file, line, "SimpleItem without a whole-number 'command'");
        }
        JsonNode params = item.path("params");
        if (!params.isArray() || params.size() != 7) {
            throw new InputException(file, line, "SimpleItem 'params' must be a list of 7 numbers");
        }
        double[] p = new double[7];
        for (int k = 0; k < 7; k++) {
            JsonNode v = params.get(k);
            if (v.isNull()) {
                p[k] = Double.NaN;
            } else if (v.isNumber()) {
                p[k] = v.doubleValue();
            } else {
                throw new InputException(file, line, "params[" + k + "] '" + v.asText() + "' is not a number");
            }
        }
        int frame = item.path("frame").asInt(MissionItem.FRAME_GLOBAL_RELATIVE_ALT);
        boolean autoContinue = item.path("autoContinue").asBoolean(true);
        // A missing position (null) means "here" to the autopilot, which MissionItem spells as 0, 0.
        double lat = Double.isNaN(p[4]) ? 0 : p[4];
        double lon = Double.isNaN(p[5]) ? 0 : p[5];
        double alt = Double.isNaN(p[6]) ? 0 : p[6];
        return new QgcMissionRules.Item(line, false, new MissionItem(command.intValue(), frame,
                (float) p[0], (float) p[1], (float) p[2], (float) p[3], lat, lon, alt, autoContinue));
    }

    private Tree parse(Path file) throws InputException {
        try (JsonParser p = json.createParser(Files.newInputStream(file))) {
            Tree tree = new Tree();
            if (p.nextToken() == null) {
                throw new InputException(file, "empty file: expected a QGroundControl plan (JSON)");
            }
            tree.root = tree.read(p);
            if (p.nextToken() != null) {
                throw new InputException(file, p.currentTokenLocation().getLineNr(), "unexpected text after the plan");
            }
            return tree;
        } catch (JsonProcessingException e) {
            JsonLocation at = e.getLocation();
            throw new InputException(file, at == null ? 0 : Math.max(0, at.getLineNr()),
                    "malformed JSON: " + e.getOriginalMessage().replaceAll("\\s+", " "));
        } catch (IOException e) {
            throw new InputException(file, "cannot be read: " + e.getMessage());
        }
    }

    /**
     * A JSON tree that remembers the line each object and list starts on: Jackson's own tree drops locations,
     * and errors in a plan must name a line.
     */
    private static final class Tree {
        private final Map<JsonNode, Integer> lines = new IdentityHashMap<>();
        private JsonNode root;

        int line(JsonNode node) {
            return lines.getOrDefault(node, 0);
        }

        JsonNode read(JsonParser p) throws IOException {
            JsonNodeFactory f = JsonNodeFactory.instance;
            JsonToken t = p.currentToken();
            int line = p.currentTokenLocation().getLineNr();
            switch (t) {
                case START_OBJECT -> {
                    ObjectNode o = f.objectNode();
                    lines.put(o, line);
                    while (p.nextToken() == JsonToken.FIELD_NAME) {
                        String name = p.currentName();
                        p.nextToken();
                        o.set(name, read(p));
                    }
                    return o;
                }
                case START_ARRAY -> {
                    ArrayNode a = f.arrayNode();
                    lines.put(a, line);
                    while (p.nextToken() != JsonToken.END_ARRAY) {
                        a.add(read(p));
                    }
                    return a;
                }
                case VALUE_STRING -> {
                    return f.textNode(p.getText());
                }
                case VALUE_NUMBER_INT -> {
                    return f.numberNode(p.getLongValue());
                }
                case VALUE_NUMBER_FLOAT -> {
                    return f.numberNode(p.getDoubleValue());
                }
                case VALUE_TRUE, VALUE_FALSE -> {
                    return f.booleanNode(t == JsonToken.VALUE_TRUE);
                }
                default -> {
                    return f.nullNode();
                }
            }
        }
    }
}
