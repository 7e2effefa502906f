id: syn-1692
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: pose
  name: wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: UNLABELED, length: 0.02535090582713392, volume: 0.0006677477821234378,
  height: 0.9928571428571428}
- {id: 1, label: ARM_B, length: 0.17931532131284336, volume: 0.10445483163216636,
  height: 0.8287815126050421}
- {id: 2, label: HEAD, length: 0.08031183108786379, volume: 0.11714203949251167, height: 0.8207282913165266}
- {id: 3, label: LEG_B, length: 0.2370833641388662, volume: 0.2509777735381093, height: 0.24553571428571427}
- {id: 4, label: BODY, length: 0.0687482610262348, volume: 0.18038729371363157, height: 0.6138392857142857}
- {id: 5, label: LEG_A, length: 0.2400325999469967, volume: 0.2421062672898979, height: 0.24553571428571427}
- {id: 6, label: ARM_A, length: 0.16915771666006124, volume: 0.10426404655155966,
  height: 0.6742063492063493}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
