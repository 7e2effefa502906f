id: syn-1870
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_C, length: 0.270593569527433, volume: 0.20256058527663462, height: 0.7974025974025973}
- {id: 1, label: LEG_B, length: 0.24853802057659144, volume: 0.23996342021033376,
  height: 0.2643239113827349}
- {id: 2, label: LOWBODY, length: 0.0768560025497575, volume: 0.05651577503429354,
  height: 0.6952380952380953}
- {id: 3, label: BODY, length: 0.04802931012345365, volume: 0.028715134887974388,
  height: 0.8441558441558442}
- {id: 4, label: LOWBODY, length: 0.047505093576608724, volume: 0.09190672153635115,
  height: 0.6428571428571427}
- {id: 5, label: LOWBODY, length: 0.034485539954333434, volume: 0.04106081390032006,
  height: 0.7483766233766233}
- {id: 6, label: HEAD, length: 0.06207914624306194, volume: 0.11129401005944214, height: 0.908225108225108}
- {id: 7, label: LEG_A, length: 0.21191331744876032, volume: 0.22798353909465016,
  height: 0.45306965761511214}
edges:
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 7]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
