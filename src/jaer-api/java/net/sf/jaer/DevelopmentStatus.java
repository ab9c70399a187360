package net.sf.jaer;

import java.lang.annotation.ElementType;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;

/** Stand-in for jAER 3.3 {@code net.sf.jaer.DevelopmentStatus}. */
@Retention(RetentionPolicy.RUNTIME)
@Target(ElementType.TYPE)
public @interface DevelopmentStatus {
    Status value();

    enum Status {
        Stable, Experimental, InDevelopment, Abstract
    }
}
