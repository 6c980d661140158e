"""Hand-drawn centre lines of farm tracks that are visible in the shared DeepGlobe scenes but not
labelled in their road masks (the masks hold the mapped roads only).

Drawn by hand (issue 21, roads helper) from looking at the image on a 64-px grid, then checked
by overlaying them on it (within about 2 px, 1 m, of the visible track's middle).  Only tracks
that are clearly visible were drawn, so the list is not complete either.  Coordinates only,
(col, row) pixels of the 1024 x 1024 image; no imagery is stored here.
``benchmarks/environment.py`` uses them for ``road_precision_visible``: the share of predicted
centre-line samples within 3 m of a mask road or of one of these tracks.
"""

#: scene image name -> list of polylines [(col, row), ...]
VISIBLE_TRACKS = {
    "343_sat.jpg": [
        [(780, 36), (755, 46), (733, 62), (722, 100), (716, 140), (705, 180), (692, 215), (680, 245), (667,
         275), (652, 310), (635, 335), (617, 365), (602, 390), (590, 415), (580, 440), (570, 460), (562,
         470), (550, 510), (535, 570), (528, 630), (538, 675), (532, 730), (522, 790), (512, 850), (500,
         910), (488, 970)],
        [(250, 200), (300, 212), (380, 226), (450, 240), (512, 256), (570, 272), (630, 287), (660, 292)],
        [(60, 355), (120, 368), (180, 378), (240, 390), (300, 402), (360, 418), (420, 435), (470, 447), (512,
         458), (545, 468)],
        [(238, 205), (222, 240), (212, 280), (207, 320), (203, 360), (200, 378)],
        [(680, 535), (640, 560), (600, 600), (570, 630), (548, 665)],
    ],
}
