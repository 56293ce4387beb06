# The chapter VIII spar for `floatsweep hydro solve`: a vertical truncated cylinder of
# 37.19 m diameter and 198.12 m draft (README.md in this folder has the command).
bodies:
  - name: spar
    cylinder: [18.595, 198.12]   # R T (m)
    size: 7.3                    # 16 panels round the waterline, 27 rows down the side
    position: [0, 0, 0]
