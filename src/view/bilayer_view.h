/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bilayer_view.h: the live view, a web page served on 127.0.0.1 that shows a running simulation
 * (particles in 3D, T_g, mean heights, Gamma) from frames its step hook hands to the server. */
#ifndef BILAYER_VIEW_H
#define BILAYER_VIEW_H

#include "bilayer.h"

typedef struct bl_view bl_view;

/* Starts the server on 127.0.0.1:port (0: a free port) and installs the view's step hook on
 * sim; at most fps frames a second are made, and only while a browser watches. On failure
 * (port in use, bad fps) the sentence is in bl_sim_error. The view ends with the simulation
 * (bl_sim_free) or bl_view_close. */
bl_status bl_view_open(bl_sim *sim, int port, double fps, bl_view **out);
/* The view of sim (NULL if none). */
bl_view *bl_sim_view(const bl_sim *sim);
/* Stops the server and removes the hook. */
void bl_view_close(bl_view *v);
int bl_view_port(const bl_view *v);
/* Browsers connected to the event stream now. */
int bl_view_watchers(const bl_view *v);
/* Frames made so far (the step hook's count). */
unsigned long bl_view_frames(const bl_view *v);
/* Makes a frame now, whether or not anyone watches (a page opened between runs sees it). */
void bl_view_snapshot(bl_view *v);

#endif
