id: syn-3436
topology: ARM*2+BODY+HEAD+LEG*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02893388799077044, volume: 0.0008002286367533582,
  height: 0.4715401785714286}
- {id: 1, label: UNLABELED, length: 0.02893388799077046, volume: 0.0005144326950557303,
  height: 0.4715401785714286}
- {id: 2, label: ARM_B, length: 0.1716431780718409, volume: 0.10751643326664763, height: 0.6835239955357142}
- {id: 3, label: LEG_B, length: 0.19983179627374167, volume: 0.2765933123749643, height: 0.2503720238095237}
- {id: 4, label: BODY, length: 0.05033825924818729, volume: 0.1264361246070306, height: 0.5949519230769232}
- {id: 5, label: HEAD, length: 0.08233543744461158, volume: 0.119519862817948, height: 0.8585526315789472}
- {id: 6, label: LEG_A, length: 0.20532191030514502, volume: 0.2630465847384968, height: 0.2503720238095237}
- {id: 7, label: ARM_A, length: 0.16783325776994443, volume: 0.10414404115461562,
  height: 0.6892281105990784}
- {id: 8, label: UNLABELED, length: 0.032813937883926975, volume: 0.0009145470134324094,
  height: 0.4745535714285714}
- {id: 9, label: UNLABELED, length: 0.032014447021061355, volume: 0.0005144326950557303,
  height: 0.4760044642857144}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
