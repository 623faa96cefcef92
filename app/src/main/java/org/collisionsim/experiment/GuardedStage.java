package org.collisionsim.experiment;

import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionStage;
import java.util.concurrent.Executor;
import java.util.function.BiConsumer;
import java.util.function.BiFunction;
import java.util.function.Consumer;
import java.util.function.Function;

/**
 * The stage a plug-in's order returns: what it chains on it runs as a stage of a {@link CompletableFuture} does,
 * but a function that throws fails the plug-in on its drone, as a throw in any other callback does (a future keeps
 * the throw to itself, and the protocol would go on as if nothing had happened). Every stage chained on it is
 * guarded the same way. The asynchronous variants are refused: a plug-in's code runs on the run's loop only.
 */
final class GuardedStage<T> implements CompletionStage<T> {

    /** What a throw of a chained function is told to, with the throw. */
    interface Guard {
        void threw(Throwable t);
    }

    private final CompletableFuture<T> future;
    private final Guard guard;

    GuardedStage(CompletableFuture<T> future, Guard guard) {
        this.future = future;
        this.guard = guard;
    }

    private <U> GuardedStage<U> next(CompletableFuture<U> f) {
        return new GuardedStage<>(f, guard);
    }

    /** Tells the guard, and gives back what the future keeps as its own failure. */
    private RuntimeException told(Throwable e) {
        guard.threw(e);
        return e instanceof RuntimeException r ? r : new IllegalStateException(e);
    }

    private <A, R> Function<A, R> guarded(Function<A, R> fn) {
        return a -> {
            try {
                return fn.apply(a);
            } catch (RuntimeException | Error e) {
                throw told(e);
            }
        };
    }

    private <A, B, R> BiFunction<A, B, R> guarded(BiFunction<A, B, R> fn) {
        return (a, b) -> {
            try {
                return fn.apply(a, b);
            } catch (RuntimeException | Error e) {
                throw told(e);
            }
        };
    }

    private static <A> Function<A, Void> function(Consumer<? super A> c) {
        return a -> {
            c.accept(a);
            return null;
        };
    }

    private static <A> Function<A, Void> function(Runnable r) {
        return a -> {
            r.run();
            return null;
        };
    }

    private static <A, B> BiFunction<A, B, Void> function(BiConsumer<? super A, ? super B> c) {
        return (a, b) -> {
            c.accept(a, b);
            return null;
        };
    }

    private static CompletableFuture<?> other(CompletionStage<?> s) {
        return s instanceof GuardedStage<?> g ? g.future : s.toCompletableFuture();
    }

    @Override
    public <U> CompletionStage<U> thenApply(Function<? super T, ? extends U> fn) {
        return next(future.thenApply(guarded(fn::apply)));
    }

    @Override
    public CompletionStage<Void> thenAccept(Consumer<? super T> action) {
        return next(future.thenApply(guarded(function(action))));
    }

    @Override
    public CompletionStage<Void> thenRun(Runnable action) {
        return next(future.thenApply(guarded(function(action))));
    }

    @Override
    public <U, V> CompletionStage<V> thenCombine(CompletionStage<? extends U> other,
                                                 BiFunction<? super T, ? super U, ? extends V> fn) {
        return next(future.thenCombine(other, guarded(fn::apply)));
    }

    @Override
    public <U> CompletionStage<Void> thenAcceptBoth(CompletionStage<? extends U> other,
                                                    BiConsumer<? super T, ? super U> action) {
        return next(future.thenCombine(other, guarded(function(action))));
    }

    @Override
    public CompletionStage<Void> runAfterBoth(CompletionStage<?> other, Runnable action) {
        return next(future.thenCombine(other(other), guarded((T a, Object b) -> {
            action.run();
            return null;
        })));
    }

    @Override
    public <U> CompletionStage<U> applyToEither(CompletionStage<? extends T> other, Function<? super T, U> fn) {
        return next(future.applyToEither(other, guarded(fn::apply)));
    }

    @Override
    public CompletionStage<Void> acceptEither(CompletionStage<? extends T> other, Consumer<? super T> action) {
        return next(future.applyToEither(other, guarded(function(action))));
    }

    @Override
    public CompletionStage<Void> runAfterEither(CompletionStage<?> other, Runnable action) {
        @SuppressWarnings("unchecked")
        CompletableFuture<Object> either = (CompletableFuture<Object>) (CompletableFuture<?>) future;
        return next(either.applyToEither(other(other).thenApply(x -> (Object) x), guarded(function(action))));
    }

    @Override
    public <U> CompletionStage<U> thenCompose(Function<? super T, ? extends CompletionStage<U>> fn) {
        return next(future.thenCompose(guarded((T t) -> other(fn.apply(t)).thenApply(u -> {
            @SuppressWarnings("unchecked")
            U typed = (U) u;
            return typed;
        }))));
    }

    @Override
    public <U> CompletionStage<U> handle(BiFunction<? super T, Throwable, ? extends U> fn) {
        return next(future.handle(guarded(fn::apply)));
    }

    @Override
    public CompletionStage<T> whenComplete(BiConsumer<? super T, ? super Throwable> action) {
        return next(future.whenComplete((t, e) -> guarded(function(action)).apply(t, e)));
    }

    @Override
    public CompletionStage<T> exceptionally(Function<Throwable, ? extends T> fn) {
        return next(future.exceptionally(guarded(fn::apply)));
    }

    @Override
    public CompletableFuture<T> toCompletableFuture() {
        return future.copy(); // a copy: completing it cannot change what the engine completes
    }

    private static <R> R async() {
        throw new UnsupportedOperationException("a plug-in's callbacks run on the run's loop: chain with "
                + "thenAccept, thenApply, ..., not their Async variants");
    }

    @Override
    public <U> CompletionStage<U> thenApplyAsync(Function<? super T, ? extends U> fn) {
        return async();
    }

    @Override
    public <U> CompletionStage<U> thenApplyAsync(Function<? super T, ? extends U> fn, Executor executor) {
        return async();
    }

    @Override
    public CompletionStage<Void> thenAcceptAsync(Consumer<? super T> action) {
        return async();
    }

    @Override
    public CompletionStage<Void> thenAcceptAsync(Consumer<? super T> action, Executor executor) {
        return async();
    }

    @Override
    public CompletionStage<Void> thenRunAsync(Runnable action) {
        return async();
    }

    @Override
    public CompletionStage<Void> thenRunAsync(Runnable action, Executor executor) {
        return async();
    }

    @Override
    public <U, V> CompletionStage<V> thenCombineAsync(CompletionStage<? extends U> other,
                                                      BiFunction<? super T, ? super U, ? extends V> fn) {
        return async();
    }

    @Override
    public <U, V> CompletionStage<V> thenCombineAsync(CompletionStage<? extends U> other,
                                                      BiFunction<? super T, ? super U, ? extends V> fn,
                                                      Executor executor) {
        return async();
    }

    @Override
    public <U> CompletionStage<Void> thenAcceptBothAsync(CompletionStage<? extends U> other,
                                                         BiConsumer<? super T, ? super U> action) {
        return async();
    }

    @Override
    public <U> CompletionStage<Void> thenAcceptBothAsync(CompletionStage<? extends U> other,
                                                         BiConsumer<? super T, ? super U> action, Executor executor) {
        return async();
    }

    @Override
    public CompletionStage<Void> runAfterBothAsync(CompletionStage<?> other, Runnable action) {
        return async();
    }

    @Override
    public CompletionStage<Void> runAfterBothAsync(CompletionStage<?> other, Runnable action, Executor executor) {
        return async();
    }

    @Override
    public <U> CompletionStage<U> applyToEitherAsync(CompletionStage<? extends T> other, Function<? super T, U> fn) {
        return async();
    }

    @Override
    public <U> CompletionStage<U> applyToEitherAsync(CompletionStage<? extends T> other, Function<? super T, U> fn,
                                                     Executor executor) {
        return async();
    }

    @Override
    public CompletionStage<Void> acceptEitherAsync(CompletionStage<? extends T> other, Consumer<? super T> action) {
        return async();
    }

    @Override
    public CompletionStage<Void> acceptEitherAsync(CompletionStage<? extends T> other, Consumer<? super T> action,
                                                   Executor executor) {
        return async();
    }

    @Override
    public CompletionStage<Void> runAfterEitherAsync(CompletionStage<?> other, Runnable action) {
        return async();
    }

    @Override
    public CompletionStage<Void> runAfterEitherAsync(CompletionStage<?> other, Runnable action, Executor executor) {
        return async();
    }

    @Override
    public <U> CompletionStage<U> thenComposeAsync(Function<? super T, ? extends CompletionStage<U>> fn) {
        return async();
    }

    @Override
    public <U> CompletionStage<U> thenComposeAsync(Function<? super T, ? extends CompletionStage<U>> fn,
                                                   Executor executor) {
        return async();
    }

    @Override
    public <U> CompletionStage<U> handleAsync(BiFunction<? super T, Throwable, ? extends U> fn) {
        return async();
    }

    @Override
    public <U> CompletionStage<U> handleAsync(BiFunction<? super T, Throwable, ? extends U> fn, Executor executor) {
        return async();
    }

    @Override
    public CompletionStage<T> whenCompleteAsync(BiConsumer<? super T, ? super Throwable> action) {
        return async();
    }

    @Override
    public CompletionStage<T> whenCompleteAsync(BiConsumer<? super T, ? super Throwable> action, Executor executor) {
        return async();
    }
}
