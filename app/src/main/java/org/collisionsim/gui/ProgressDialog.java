package org.collisionsim.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.Window;
import java.util.List;
import java.util.Locale;
import javax.swing.JDialog;
import javax.swing.JScrollPane;
import javax.swing.JTable;
import javax.swing.table.AbstractTableModel;
import javax.swing.table.DefaultTableCellRenderer;
import org.collisionsim.experiment.DroneSnapshot;
import org.collisionsim.experiment.FleetSnapshot;

/** The progress dialog (fig. 7): per drone, live, where it is, how it flies, and its protocol state. */
final class ProgressDialog extends JDialog {

    private static final String[] COLUMNS = {"Drone", "Latitude", "Longitude", "Altitude (m)", "Speed (m/s)",
        "Heading (°)", "Mode", "Armed", "Protocol state", "Avoiding", "Waypoint"};

    private final Model model = new Model();

    ProgressDialog(Window owner) {
        super(owner, "Test progress", ModalityType.MODELESS);
        setName("progress");
        JTable table = new JTable(model);
        table.setName("progress.table");
        table.setFillsViewportHeight(true);
        table.setDefaultRenderer(Object.class, new DefaultTableCellRenderer() {
            @Override
            public Component getTableCellRendererComponent(JTable t, Object value, boolean selected,
                                                           boolean focus, int row, int column) {
                Component c = super.getTableCellRendererComponent(t, value, selected, focus, row, column);
                if (!selected) {
                    c.setBackground(column == 8 ? StateColours.of(String.valueOf(value)).brighter()
                            : t.getBackground());
                    c.setForeground(Color.BLACK);
                }
                return c;
            }
        });
        add(new JScrollPane(table), BorderLayout.CENTER);
        setSize(900, 260);
        setLocationRelativeTo(owner);
    }

    void show(FleetSnapshot s) {
        model.rows = s.drones();
        model.fireTableDataChanged();
    }

    int rows() {
        return model.getRowCount();
    }

    private static final class Model extends AbstractTableModel {
        List<DroneSnapshot> rows = List.of();

        @Override
        public int getRowCount() {
            return rows.size();
        }

        @Override
        public int getColumnCount() {
            return COLUMNS.length;
        }

        @Override
        public String getColumnName(int column) {
            return COLUMNS[column];
        }

        @Override
        public Object getValueAt(int row, int column) {
            DroneSnapshot d = rows.get(row);
            boolean p = d.hasPosition();
            return switch (column) {
                case 0 -> d.id();
                case 1 -> p ? String.format(Locale.ROOT, "%.6f", d.position().latDeg()) : "";
                case 2 -> p ? String.format(Locale.ROOT, "%.6f", d.position().lonDeg()) : "";
                case 3 -> p ? String.format(Locale.ROOT, "%.1f", d.position().altM()) : "";
                case 4 -> String.format(Locale.ROOT, "%.1f", d.groundSpeedMps());
                case 5 -> String.format(Locale.ROOT, "%.0f", d.headingDeg());
                case 6 -> d.mode();
                case 7 -> d.armed() ? "yes" : d.landed() ? "landed" : "no";
                case 8 -> d.protocol().state();
                case 9 -> d.protocol().avoidingId() < 0 ? "" : "drone " + d.protocol().avoidingId();
                default -> d.currentWaypoint() + "/" + Math.max(0, d.waypointCount() - 1);
            };
        }
    }
}
