# Made by texmap bench: run `gnuplot plots.gp` in this folder to draw the SVGs again.
set terminal svg size 800,520 dynamic font 'sans,11' background rgb 'white'
set termoption noenhanced
set logscale xy
set grid
set key outside right top
set bmargin 5
set output 'filters-floor-90-checker.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'floor-90, checker, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-floor-90-checker.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-floor-90-photo.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'floor-90, photo, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-floor-90-photo.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-floor-90-sinusoid.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'floor-90, sinusoid, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-floor-90-sinusoid.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-floor-30-checker.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'floor-30, checker, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-floor-30-checker.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-floor-30-photo.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'floor-30, photo, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-floor-30-photo.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-floor-30-sinusoid.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'floor-30, sinusoid, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-floor-30-sinusoid.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-floor-10-checker.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'floor-10, checker, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-floor-10-checker.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-floor-10-photo.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'floor-10, photo, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-floor-10-photo.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-floor-10-sinusoid.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'floor-10, sinusoid, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-floor-10-sinusoid.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-floor-3-checker.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'floor-3, checker, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-floor-3-checker.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-floor-3-photo.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'floor-3, photo, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-floor-3-photo.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-floor-3-sinusoid.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'floor-3, sinusoid, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-floor-3-sinusoid.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-one-axis-checker.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'one-axis, checker, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-one-axis-checker.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-one-axis-photo.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'one-axis, photo, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-one-axis-photo.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-one-axis-sinusoid.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'one-axis, sinusoid, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-one-axis-sinusoid.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-rotated-45-checker.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'rotated-45, checker, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-rotated-45-checker.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-rotated-45-photo.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'rotated-45, photo, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-rotated-45-photo.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-rotated-45-sinusoid.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'rotated-45, sinusoid, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-rotated-45-sinusoid.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-closeup-checker.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'closeup, checker, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-closeup-checker.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-closeup-photo.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'closeup, photo, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-closeup-photo.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
set output 'filters-closeup-sinusoid.svg'
set label 1 'N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4' at screen 0.01, 0.02 font ',8'
set title 'closeup, sinusoid, 256x256: error against time, one point a method'
set xlabel 'ms a frame (median, glFinish included)'
set ylabel 'RMSE against the ground truth (8-bit steps)'
plot 'data/filters-closeup-sinusoid.dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \
     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware sampler', \
     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader sampler (solution)', \
     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle
unset label 1
set output 'growth.svg'
set title 'floor-10, checker: time against pixels'
set xlabel 'pixels'
set ylabel 'ms a frame (median, glFinish included)'
plot 'data/growth.dat' index 0 using 1:2 with linespoints title "NEAREST", \
     'data/growth.dat' index 1 using 1:2 with linespoints title "LINEAR", \
     'data/growth.dat' index 2 using 1:2 with linespoints title "NEAREST_MIPMAP_NEAREST", \
     'data/growth.dat' index 3 using 1:2 with linespoints title "LINEAR_MIPMAP_NEAREST", \
     'data/growth.dat' index 4 using 1:2 with linespoints title "NEAREST_MIPMAP_LINEAR", \
     'data/growth.dat' index 5 using 1:2 with linespoints title "LINEAR_MIPMAP_LINEAR", \
     'data/growth.dat' index 6 using 1:2 with linespoints title "aniso 2x", \
     'data/growth.dat' index 7 using 1:2 with linespoints title "aniso 4x", \
     'data/growth.dat' index 8 using 1:2 with linespoints title "aniso 8x", \
     'data/growth.dat' index 9 using 1:2 with linespoints title "aniso 16x", \
     'data/growth.dat' index 10 using 1:2 with linespoints title "trilinear 2x2", \
     'data/growth.dat' index 11 using 1:2 with linespoints title "trilinear 4x4", \
     'data/growth.dat' index 12 using 1:2 with linespoints title "NEAREST (shader)", \
     'data/growth.dat' index 13 using 1:2 with linespoints title "LINEAR (shader)", \
     'data/growth.dat' index 14 using 1:2 with linespoints title "NEAREST_MIPMAP_NEAREST (shader)", \
     'data/growth.dat' index 15 using 1:2 with linespoints title "LINEAR_MIPMAP_NEAREST (shader)", \
     'data/growth.dat' index 16 using 1:2 with linespoints title "NEAREST_MIPMAP_LINEAR (shader)", \
     'data/growth.dat' index 17 using 1:2 with linespoints title "LINEAR_MIPMAP_LINEAR (shader)", \
     'data/growth.dat' index 18 using 1:2 with linespoints title "trilinear 2x2 (shader)", \
     'data/growth.dat' index 19 using 1:2 with linespoints title "trilinear 4x4 (shader)"
unset label 1
unset logscale
set datafile missing '-'
set yrange [0:*]
set y2tics
set output 'bounces.svg'
set title 'lab 4, step 4: bounces against error and time'
set xlabel 'bounces'
set ylabel 'mean error against the converged stone (8-bit steps)'
set y2label 'ms a frame'
plot 'data/bounces.dat' using 1:2 with linespoints pt 7 title 'error', '' using 1:3 axes x1y2 with linespoints pt 5 title 'time'
unset y2tics
unset y2label
set autoscale y
unset label 1
set logscale x
set yrange [0:*]
set y2tics
set output 'parallax.svg'
set title 'lab 3: the cube map against the hung pictures'
set xlabel 'side of the cube of pictures'
set ylabel 'parallax, RMSE (8-bit steps)'
set y2label 'ms a frame'
plot 'data/parallax.dat' using 1:2 with linespoints pt 7 title 'cube map error', '' using 1:3 axes x1y2 with linespoints pt 5 title 'hung pictures (step 7) ms', '' using 1:4 axes x1y2 with linespoints pt 9 title 'both (step 8) ms'
unset y2tics
unset y2label
unset logscale
set autoscale y
unset label 1
unset logscale
set logscale y
set output 'lab4-methods.svg'
set title 'lab 4: each method against the better one, and its time'
set xlabel 'ms a frame'
set ylabel 'mean error against the better method (8-bit steps)'
plot 'data/lab4-methods.dat' using 1:2 with points pt 7 notitle, '' using 1:2:3 with labels offset 1,0.5 left notitle
unset logscale
set logscale xy
set output 'shading-growth.svg'
set title 'labs 3 and 4: time against pixels'
set xlabel 'pixels'
set ylabel 'ms a frame (median, glFinish included)'
plot 'data/shading-growth.dat' index 0 using 1:2 with linespoints title '03-mirror mirror step 6', \
     'data/shading-growth.dat' index 1 using 1:2 with linespoints title '04-diamond diamond step 7'
