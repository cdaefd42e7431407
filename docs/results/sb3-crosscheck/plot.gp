# Training return per 2500-step episode, SB3 vs etank's SAC on etank's Pendulum (curves.csv from compare.py).
#   gnuplot -e "seeds='0 7'" plot.gp   → sb3_vs_etank_training_return.png (seeds in compare.py's order)
set terminal pngcairo size 1500,450 font ",10"
set output "sb3_vs_etank_training_return.png"
set datafile separator ","
set key bottom right
set xlabel "training episode (2500 steps, one update per step)"
set ylabel "return per training episode"
set yrange [0:2600]
set grid
if (!exists("seeds")) seeds = "0 7"
set multiplot layout 1,words(seeds)
do for [seed_index=0:words(seeds)-1] {
  set title sprintf("seed %s", word(seeds, seed_index + 1))
  first = 2 + 3 * seed_index
  plot for [c=first:first+2] "curves.csv" using 1:c with linespoints pointsize 0.5 title columnheader(c)
}
unset multiplot
