package net.sf.jaer.graphics;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.graphics.AEViewer}, the viewer window: only its type, for
 * {@code AEChip.getAeViewer()}, which is null in a chain without a viewer (as in the tests).
 */
public class AEViewer extends javax.swing.JFrame {
    private static final long serialVersionUID = 1L;

    private AEViewer() {
    }
}
