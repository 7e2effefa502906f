id: syn-4414
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2040
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2040
nodes:
- {id: 0, label: BODY_LEGS, length: 0.06130331899063055, volume: 0.16751592356687897,
  height: 0.5512265512265512}
- {id: 1, label: LEG_B, length: 0.20824865200244727, volume: 0.15464968152866243,
  height: 0.21233238306409036}
- {id: 2, label: BODY, length: 0.06846738054103493, volume: 0.12777070063694268, height: 0.7022977022977023}
- {id: 3, label: LEG_A, length: 0.21565083798155146, volume: 0.15375796178343948,
  height: 0.21764069264069263}
- {id: 4, label: LOWBODY, length: 0.05079604524501528, volume: 0.044585987261146494,
  height: 0.5766233766233766}
- {id: 5, label: ARM_B, length: 0.1908983230663979, volume: 0.11312101910828025, height: 0.7288961038961039}
- {id: 6, label: HEAD, length: 0.08203410986731662, volume: 0.13694267515923567, height: 0.9017857142857142}
- {id: 7, label: ARM_A, length: 0.12260133230560603, volume: 0.10165605095541401,
  height: 0.6870748299319729}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [2, 7]
- [5, 6]
- [5, 7]
- [6, 7]
