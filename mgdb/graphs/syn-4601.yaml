id: syn-4601
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1005
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1005
nodes:
- {id: 0, label: LOWARM_A, length: 0.07773865718471702, volume: 0.06417270442111489,
  height: 0.5636363636363636}
- {id: 1, label: BODY_LEGS, length: 0.14063263192103068, volume: 0.2296318201981369,
  height: 0.49374416433239954}
- {id: 2, label: BODY_ARM, length: 0.10111627329433111, volume: 0.162501848292178,
  height: 0.6941176470588235}
- {id: 3, label: LEG_B, length: 0.21835008337832568, volume: 0.11481591009906846,
  height: 0.1717416378316032}
- {id: 4, label: LEG_A, length: 0.21695104905906093, volume: 0.10372615703090343,
  height: 0.16717086834733894}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.13297131061442194, volume: 0.2309625905663167,
  height: 0.888235294117647}
- {id: 6, label: ARM_A, length: 0.11223999454811248, volume: 0.09418896939228152,
  height: 0.6882352941176471}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
