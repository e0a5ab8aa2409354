# The harnesses and their longest inputs, sourced by fuzz/run.sh and fuzz/campaign.sh.
# Element inputs are a few dozen bytes; number texts reach the parser's 4096-character limit.
stages=(element kernel geometry generate forest balance tessellate voronoi check io solve)
declare -A max_len=([element]=256 [kernel]=4200 [geometry]=8192 [generate]=10 [forest]=128 [balance]=128 [tessellate]=64 [voronoi]=64 [check]=256 [io]=16384 [solve]=512)
