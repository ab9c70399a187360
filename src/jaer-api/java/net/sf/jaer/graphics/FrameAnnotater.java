package net.sf.jaer.graphics;

import com.jogamp.opengl.GLAutoDrawable;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.graphics.FrameAnnotater}. jAER calls {@link #annotate} with a GL2
 * context current, in chip pixel coordinates with (0,0) at the lower-left pixel.
 */
public interface FrameAnnotater {
    void setAnnotationEnabled(boolean yes);

    boolean isAnnotationEnabled();

    void annotate(GLAutoDrawable drawable);
}
