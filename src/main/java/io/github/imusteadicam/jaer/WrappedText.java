package io.github.imusteadicam.jaer;

import java.util.ArrayList;
import java.util.List;
import java.util.function.ToDoubleFunction;

/**
 * Word wrapping for the filter's texts in jAER: tooltips (HTML lines of at most {@link #TOOLTIP_CHARS}
 * characters; Swing shows a plain tooltip as one line, however long) and the overlay's lines (by their
 * drawn width, so that they stay on the display).
 */
final class WrappedText {
    /** Characters per tooltip line: about 450 px in the tooltip font. */
    static final int TOOLTIP_CHARS = 72;
    /** What ends a line that was cut short. */
    static final String CUT = "...";

    private WrappedText() {
    }

    /**
     * Splits {@code text} at spaces into lines no wider than {@code maxWidth} as measured by
     * {@code width}; a word wider than that on its own is broken inside. Never returns an empty list.
     */
    static List<String> wrap(String text, ToDoubleFunction<String> width, double maxWidth) {
        List<String> lines = new ArrayList<>();
        StringBuilder line = new StringBuilder();
        for (String word : text.strip().split("\\s+")) {
            String candidate = line.isEmpty() ? word : line + " " + word;
            if (width.applyAsDouble(candidate) <= maxWidth) {
                line.setLength(0);
                line.append(candidate);
                continue;
            }
            if (!line.isEmpty()) {
                lines.add(line.toString());
                line.setLength(0);
            }
            String rest = word;
            while (rest.length() > 1 && width.applyAsDouble(rest) > maxWidth) {
                int n = 1;
                while (n < rest.length() - 1 && width.applyAsDouble(rest.substring(0, n + 1)) <= maxWidth) {
                    n++;
                }
                lines.add(rest.substring(0, n));
                rest = rest.substring(n);
            }
            line.append(rest);
        }
        if (!line.isEmpty() || lines.isEmpty()) {
            lines.add(line.toString());
        }
        return lines;
    }

    /**
     * The lines of {@code paragraphs}, each wrapped to {@code maxWidth}, at most {@code maxLines} of them:
     * when more would be needed, the last kept line ends in {@link #CUT} (and still fits).
     */
    static List<String> fit(String[] paragraphs, ToDoubleFunction<String> width, double maxWidth, int maxLines) {
        List<String> all = new ArrayList<>();
        for (String p : paragraphs) {
            if (p != null && !p.isBlank()) {
                all.addAll(wrap(p, width, maxWidth));
            }
        }
        if (all.size() <= maxLines) {
            return all;
        }
        List<String> kept = new ArrayList<>(all.subList(0, maxLines));
        String last = kept.get(maxLines - 1);
        while (!last.isEmpty() && width.applyAsDouble(last + CUT) > maxWidth) {
            last = last.substring(0, last.length() - 1);
        }
        kept.set(maxLines - 1, last.stripTrailing() + CUT);
        return kept;
    }

    /** {@code text} as an HTML tooltip of lines of at most {@link #TOOLTIP_CHARS} characters. */
    static String tooltip(String text) {
        StringBuilder b = new StringBuilder("<html>");
        List<String> lines = wrap(text, String::length, TOOLTIP_CHARS);
        for (int i = 0; i < lines.size(); i++) {
            if (i > 0) {
                b.append("<br>");
            }
            b.append(escape(lines.get(i)));
        }
        return b.append("</html>").toString();
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }
}
