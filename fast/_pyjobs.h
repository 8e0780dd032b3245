/*
 * Python buffers and worker threads for the batch entry points of fast/_walk.c and
 * fast/_real.c (one copy of each helper; include after <Python.h> and <pthread.h>).
 *
 * get_buffer: a C-contiguous view of `items` items of `itemsize` bytes (items < 0: any
 * count), ValueError naming the argument otherwise; release: drop a view once.
 * run_jobs: jobs[0..count) on threads, the first on the calling thread; a thread that
 * cannot be started has its job run on the calling thread, so every job runs exactly
 * once whatever the system allows. count <= MAX_THREADS.
 */
#ifndef VOXLINE_PYJOBS_H
#define VOXLINE_PYJOBS_H

#ifndef MAX_THREADS
#define MAX_THREADS 256
#endif

typedef struct {
    Py_buffer view;
    int held;
} Buf;

static int get_buffer(PyObject *obj, Buf *b, int writable, Py_ssize_t itemsize,
                      Py_ssize_t items, const char *name)
{
    int flags = PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0);
    if (PyObject_GetBuffer(obj, &b->view, flags) < 0)
        return -1;
    b->held = 1;
    if (b->view.itemsize != itemsize || (items >= 0 && b->view.len != items * itemsize)) {
        PyErr_Format(PyExc_ValueError, "%s: expected %zd items of %zd bytes", name, items,
                     itemsize);
        return -1;
    }
    return 0;
}

static void release(Buf *b)
{
    if (b->held)
        PyBuffer_Release(&b->view);
    b->held = 0;
}

static void run_jobs(void *(*body)(void *), void *jobs, size_t size, int count)
{
    pthread_t ids[MAX_THREADS];
    int started[MAX_THREADS];
    for (int t = 1; t < count; t++)
        started[t] = pthread_create(&ids[t], NULL, body, (char *)jobs + t * size) == 0;
    body(jobs);
    for (int t = 1; t < count; t++) {
        if (started[t])
            pthread_join(ids[t], NULL);
        else
            body((char *)jobs + t * size);
    }
}

#endif
