package io.github.imusteadicam.jaer.it;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.io.IOException;
import java.lang.annotation.Retention;
import java.lang.annotation.Target;
import java.lang.reflect.Constructor;
import java.lang.reflect.Field;
import java.lang.reflect.Member;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.lang.reflect.Type;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import javax.tools.JavaCompiler;
import javax.tools.ToolProvider;
import org.junit.jupiter.api.Test;

/**
 * Keeps the compile-time stand-in (src/jaer-api/java) exact: compiles it on the side and checks, by reflection,
 * that every public/protected type, field, constructor and method it declares exists in the real jAER 3.3 with
 * the same generic signature, visibility, static/abstract-ness and (when jAER's is final) finality; that its
 * superclass and interfaces are ones the real class also has; that enum constants exist; and that annotation
 * retention and targets match. Members the stand-in leaves out are fine (it is deliberately minimal).
 */
class StandInSignatureIT {

    private final List<String> problems = new ArrayList<>();
    private int checked;

    @Test
    void standInMatchesRealJaer() throws Exception {
        Path src = Path.of(System.getProperty("jaer.standin.dir", "src/jaer-api/java"));
        Path out = Path.of(System.getProperty("steadicam.buildDir", "target"), "standin-signature-check");
        List<String> files;
        try (Stream<Path> s = Files.walk(src)) {
            files = s.filter(p -> p.toString().endsWith(".java")).map(Path::toString).collect(Collectors.toList());
        }
        String jogl = Arrays.stream(System.getProperty("java.class.path").split(File.pathSeparator))
                .filter(e -> {
                    String n = new File(e).getName();
                    return n.startsWith("jogl") || n.startsWith("gluegen") || n.startsWith("jogamp");
                }).collect(Collectors.joining(File.pathSeparator));
        Files.createDirectories(out);
        JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        List<String> args = new ArrayList<>(List.of("--release", "17", "-proc:none", "-nowarn", "-d", out.toString(), "-cp", jogl));
        args.addAll(files);
        int rc = javac.run(null, null, null, args.toArray(String[]::new));
        assertTrue(rc == 0, "stand-in does not compile");

        List<URL> urls = new ArrayList<>();
        urls.add(out.toUri().toURL());
        for (String e : jogl.split(File.pathSeparator)) {
            if (!e.isEmpty()) {
                urls.add(new File(e).toURI().toURL());
            }
        }
        List<String> classNames = classNames(out);
        try (URLClassLoader standIn = new URLClassLoader(urls.toArray(URL[]::new), ClassLoader.getPlatformClassLoader())) {
            ClassLoader real = getClass().getClassLoader();
            for (String name : classNames) {
                Class<?> s = Class.forName(name, false, standIn);
                if (!isApi(s.getModifiers())) {
                    continue;
                }
                Class<?> r;
                try {
                    r = Class.forName(name, false, real);
                } catch (ClassNotFoundException e) {
                    problems.add("type missing in jAER: " + name);
                    continue;
                }
                compareType(s, r);
            }
        }
        System.out.printf("stand-in signature check: %d types, %d members checked against %s, %d problem(s)%n",
                classNames.size(), checked, System.getProperty("jaer.home"), problems.size());
        problems.forEach(p -> System.out.println("  " + p));
        assertTrue(problems.isEmpty(), "stand-in differs from jAER 3.3:\n" + String.join("\n", problems));
    }

    private static List<String> classNames(Path root) throws IOException {
        try (Stream<Path> s = Files.walk(root)) {
            return s.filter(p -> p.toString().endsWith(".class"))
                    .map(p -> root.relativize(p).toString().replace(File.separatorChar, '.').replaceAll("\\.class$", ""))
                    .sorted().collect(Collectors.toList());
        }
    }

    private static boolean isApi(int mod) {
        return Modifier.isPublic(mod) || Modifier.isProtected(mod);
    }

    private static String vis(int mod) {
        return Modifier.isPublic(mod) ? "public" : Modifier.isProtected(mod) ? "protected" : "package/private";
    }

    private static String names(Type[] ts) {
        return Arrays.stream(ts).map(Type::getTypeName).collect(Collectors.joining(","));
    }

    private void compareType(Class<?> s, Class<?> r) {
        String n = s.getName();
        checked++;
        if (s.isInterface() != r.isInterface() || s.isEnum() != r.isEnum() || s.isAnnotation() != r.isAnnotation()
                || s.isRecord() != r.isRecord()) {
            problems.add(n + ": kind differs");
        }
        if (!vis(s.getModifiers()).equals(vis(r.getModifiers())) || Modifier.isAbstract(s.getModifiers()) != Modifier.isAbstract(r.getModifiers())
                || Modifier.isFinal(s.getModifiers()) != Modifier.isFinal(r.getModifiers())
                || Modifier.isStatic(s.getModifiers()) != Modifier.isStatic(r.getModifiers())) {
            problems.add(n + ": modifiers " + Modifier.toString(s.getModifiers()) + " vs jAER " + Modifier.toString(r.getModifiers()));
        }
        if (!Arrays.toString(s.getTypeParameters()).equals(Arrays.toString(r.getTypeParameters()))) {
            problems.add(n + ": type parameters " + Arrays.toString(s.getTypeParameters()) + " vs " + Arrays.toString(r.getTypeParameters()));
        }
        if (s.getSuperclass() != null && !isAncestorName(s.getSuperclass().getName(), r)) {
            problems.add(n + ": superclass " + s.getSuperclass().getName() + " is not a superclass of jAER's");
        }
        for (Class<?> i : s.getInterfaces()) {
            if (!implementsName(r, i.getName())) {
                problems.add(n + ": jAER's type does not implement " + i.getName());
            }
        }
        if (s.isEnum()) {
            List<String> realConstants = Arrays.stream(r.getEnumConstants()).map(c -> ((Enum<?>) c).name()).toList();
            for (Object c : s.getEnumConstants()) {
                if (!realConstants.contains(((Enum<?>) c).name())) {
                    problems.add(n + ": enum constant missing in jAER: " + c);
                }
            }
        }
        if (s.isAnnotation()) {
            if (!Objects.equals(str(s.getAnnotation(Retention.class)), str(r.getAnnotation(Retention.class)))
                    || !Objects.equals(str(s.getAnnotation(Target.class)), str(r.getAnnotation(Target.class)))) {
                problems.add(n + ": @Retention/@Target differ");
            }
        }
        for (Field f : s.getDeclaredFields()) {
            if (!isApi(f.getModifiers()) || f.isSynthetic() || f.isEnumConstant()) {
                continue;
            }
            checked++;
            Field rf = findField(r, f.getName());
            if (rf == null) {
                problems.add(n + ": field missing in jAER: " + f.getName());
            } else if (!f.getGenericType().getTypeName().equals(rf.getGenericType().getTypeName())
                    || !vis(f.getModifiers()).equals(vis(rf.getModifiers()))
                    || Modifier.isStatic(f.getModifiers()) != Modifier.isStatic(rf.getModifiers())
                    || Modifier.isFinal(f.getModifiers()) != Modifier.isFinal(rf.getModifiers())) {
                problems.add(n + ": field " + f.toGenericString() + " vs jAER " + rf.toGenericString());
            }
        }
        for (Constructor<?> c : s.getDeclaredConstructors()) {
            if (!isApi(c.getModifiers()) || c.isSynthetic()) {
                continue;
            }
            checked++;
            Constructor<?> rc = Arrays.stream(r.getDeclaredConstructors())
                    .filter(x -> sameErasure(x.getParameterTypes(), c.getParameterTypes())).findFirst().orElse(null);
            if (rc == null) {
                problems.add(n + ": constructor missing in jAER: " + c.toGenericString());
            } else if (!vis(c.getModifiers()).equals(vis(rc.getModifiers()))
                    || !names(c.getGenericParameterTypes()).equals(names(rc.getGenericParameterTypes()))) {
                problems.add(n + ": constructor " + c.toGenericString() + " vs jAER " + rc.toGenericString());
            }
        }
        for (Method m : s.getDeclaredMethods()) {
            if (!isApi(m.getModifiers()) || m.isSynthetic() || m.isBridge()) {
                continue;
            }
            checked++;
            Method rm = findMethod(r, m);
            if (rm == null) {
                problems.add(n + ": method missing in jAER: " + m.toGenericString());
                continue;
            }
            boolean same = m.getGenericReturnType().getTypeName().equals(rm.getGenericReturnType().getTypeName())
                    && names(m.getGenericParameterTypes()).equals(names(rm.getGenericParameterTypes()))
                    && vis(m.getModifiers()).equals(vis(rm.getModifiers()))
                    && Modifier.isStatic(m.getModifiers()) == Modifier.isStatic(rm.getModifiers())
                    && Modifier.isAbstract(m.getModifiers()) == Modifier.isAbstract(rm.getModifiers())
                    && (!Modifier.isFinal(rm.getModifiers()) || Modifier.isFinal(m.getModifiers()))
                    && m.isDefault() == rm.isDefault()
                    && names(m.getGenericExceptionTypes()).equals(names(rm.getGenericExceptionTypes()))
                    && Objects.equals(m.getDefaultValue(), rm.getDefaultValue());
            if (!same) {
                problems.add(n + ": method " + m.toGenericString() + " vs jAER " + rm.toGenericString());
            }
        }
    }

    private static String str(Object o) {
        return o == null ? null : o.toString();
    }

    private static boolean isAncestorName(String superName, Class<?> r) {
        for (Class<?> c = r.getSuperclass(); c != null; c = c.getSuperclass()) {
            if (c.getName().equals(superName)) {
                return true;
            }
        }
        return superName.equals("java.lang.Object");
    }

    private static boolean implementsName(Class<?> r, String iface) {
        for (Class<?> c = r; c != null; c = c.getSuperclass()) {
            for (Class<?> i : c.getInterfaces()) {
                if (i.getName().equals(iface) || implementsName(i, iface)) {
                    return true;
                }
            }
        }
        return false;
    }

    private static Field findField(Class<?> r, String name) {
        for (Class<?> c = r; c != null; c = c.getSuperclass()) {
            for (Field f : c.getDeclaredFields()) {
                if (f.getName().equals(name) && (isApi(f.getModifiers()) || c == r)) {
                    return f;
                }
            }
        }
        return null;
    }

    private static Method findMethod(Class<?> r, Method m) {
        List<Class<?>> todo = new ArrayList<>();
        for (Class<?> c = r; c != null; c = c.getSuperclass()) {
            todo.add(c);
        }
        todo.addAll(Arrays.asList(r.getInterfaces()));
        for (Class<?> c : todo) {
            for (Method x : c.getDeclaredMethods()) {
                if (!x.isBridge() && x.getName().equals(m.getName()) && sameErasure(x.getParameterTypes(), m.getParameterTypes())) {
                    return x;
                }
            }
        }
        return null;
    }

    private static boolean sameErasure(Class<?>[] a, Class<?>[] b) {
        if (a.length != b.length) {
            return false;
        }
        for (int i = 0; i < a.length; i++) {
            if (!a[i].getName().equals(b[i].getName())) {
                return false;
            }
        }
        return true;
    }

    @SuppressWarnings("unused")
    private static String describe(Member m) {
        return m.getDeclaringClass().getSimpleName() + "." + m.getName();
    }
}
