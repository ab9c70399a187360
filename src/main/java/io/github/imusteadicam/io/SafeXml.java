package io.github.imusteadicam.io;

import java.io.IOException;
import javax.xml.XMLConstants;
import javax.xml.parsers.DocumentBuilder;
import javax.xml.parsers.DocumentBuilderFactory;
import javax.xml.parsers.ParserConfigurationException;
import org.w3c.dom.Document;
import org.xml.sax.InputSource;
import org.xml.sax.SAXException;

/**
 * The JDK's XML parser set up for XML read from files: no DTDs, no external entities, no includes.
 * One builder per thread, reset after each parse: setting up a factory and a builder cost more than
 * parsing a recording's stream description.
 */
public final class SafeXml {
    private static final ThreadLocal<DocumentBuilder> BUILDER = ThreadLocal.withInitial(SafeXml::newBuilder);

    private SafeXml() {}

    /** Parses {@code source} with this thread's builder (DOCTYPEs refused, external access off: XXE). */
    public static Document parse(InputSource source) throws SAXException, IOException {
        DocumentBuilder b = BUILDER.get();
        try {
            return b.parse(source);
        } finally {
            b.reset(); // drops the parsed document and any state a failed parse left
            b.setErrorHandler(null);
        }
    }

    private static DocumentBuilder newBuilder() {
        try {
            DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
            f.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
            f.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
            f.setAttribute(XMLConstants.ACCESS_EXTERNAL_DTD, "");
            f.setAttribute(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
            f.setExpandEntityReferences(false);
            f.setXIncludeAware(false);
            f.setNamespaceAware(false);
            DocumentBuilder b = f.newDocumentBuilder();
            b.setErrorHandler(null);
            return b;
        } catch (ParserConfigurationException e) {
            throw new IllegalStateException("the JDK's XML parser refuses the secure settings", e);
        }
    }
}
