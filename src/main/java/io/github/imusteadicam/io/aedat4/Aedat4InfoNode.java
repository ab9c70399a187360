package io.github.imusteadicam.io.aedat4;

import io.github.imusteadicam.io.SafeXml;
import java.io.StringReader;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.Node;
import org.xml.sax.InputSource;

/**
 * Reads and writes the IOHeader's {@code infoNode}: DV's XML dump of the {@code outInfo} configuration
 * node, one child node per stream named by its stream id. The written form is the one dv-processing 2.0.4
 * writes (checked against a file it wrote): {@code <dv version="2.0">}, nodes with {@code name} and
 * {@code path}, {@code <attr key type>} children sorted by key, four-space indentation.
 */
final class Aedat4InfoNode {
    private Aedat4InfoNode() {}

    /** The streams described in {@code xml}, sorted by id. */
    static List<Aedat4Stream> parse(String xml) throws Aedat4DataException {
        Document doc;
        try {
            // the XML comes from a file: no DTDs, no external entities
            doc = SafeXml.parse(new InputSource(new StringReader(xml.trim())));
        } catch (Exception e) {
            throw new Aedat4DataException("the stream description XML does not parse: " + e.getMessage(), e);
        }
        Element outInfo = findNode(doc.getDocumentElement(), "outInfo");
        if (outInfo == null) {
            throw new Aedat4DataException("the stream description XML has no 'outInfo' node");
        }
        List<Aedat4Stream> streams = new ArrayList<>();
        for (Node n = outInfo.getFirstChild(); n != null; n = n.getNextSibling()) {
            if (!(n instanceof Element e) || !"node".equals(e.getTagName())) {
                continue;
            }
            int id;
            try {
                id = Integer.parseInt(e.getAttribute("name").trim());
            } catch (NumberFormatException ex) {
                continue;
            }
            Aedat4Stream s = new Aedat4Stream(id);
            readAttrs(e, s.attrs);
            for (Node c = e.getFirstChild(); c != null; c = c.getNextSibling()) {
                if (c instanceof Element ce && "node".equals(ce.getTagName()) && "info".equals(ce.getAttribute("name"))) {
                    readAttrs(ce, s.info);
                }
            }
            streams.add(s);
        }
        streams.sort(Comparator.comparingInt(s -> s.id));
        return streams;
    }

    private static Element findNode(Element e, String name) {
        if ("node".equals(e.getTagName()) && name.equals(e.getAttribute("name"))) {
            return e;
        }
        for (Node n = e.getFirstChild(); n != null; n = n.getNextSibling()) {
            if (n instanceof Element c) {
                Element found = findNode(c, name);
                if (found != null) {
                    return found;
                }
            }
        }
        return null;
    }

    private static void readAttrs(Element node, Map<String, Aedat4Stream.Attr> into) {
        for (Node n = node.getFirstChild(); n != null; n = n.getNextSibling()) {
            if (n instanceof Element a && "attr".equals(a.getTagName())) {
                into.put(a.getAttribute("key"), new Aedat4Stream.Attr(a.getAttribute("type"), a.getTextContent()));
            }
        }
    }

    static String format(List<Aedat4Stream> streams) {
        StringBuilder sb = new StringBuilder(512 + 600 * streams.size());
        sb.append("<dv version=\"2.0\">\n");
        sb.append("    <node name=\"outInfo\" path=\"/outInfo/\">\n");
        for (Aedat4Stream s : streams) {
            String path = "/outInfo/" + s.id + "/";
            sb.append("        <node name=\"").append(s.id).append("\" path=\"").append(path).append("\">\n");
            appendAttrs(sb, s.attrs, "            ");
            if (!s.info.isEmpty()) {
                sb.append("            <node name=\"info\" path=\"").append(path).append("info/\">\n");
                appendAttrs(sb, s.info, "                ");
                sb.append("            </node>\n");
            }
            sb.append("        </node>\n");
        }
        sb.append("    </node>\n");
        sb.append("</dv>\n");
        return sb.toString();
    }

    private static void appendAttrs(StringBuilder sb, Map<String, Aedat4Stream.Attr> attrs, String indent) {
        for (Map.Entry<String, Aedat4Stream.Attr> a : attrs.entrySet()) {
            sb.append(indent).append("<attr key=\"").append(escape(a.getKey())).append("\" type=\"")
                    .append(escape(a.getValue().type())).append("\">").append(escape(a.getValue().value()))
                    .append("</attr>\n");
        }
    }

    private static String escape(String s) {
        StringBuilder sb = new StringBuilder(s.length());
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            switch (c) {
                case '&' -> sb.append("&amp;");
                case '<' -> sb.append("&lt;");
                case '>' -> sb.append("&gt;");
                case '"' -> sb.append("&quot;");
                default -> sb.append(c);
            }
        }
        return sb.toString();
    }
}
