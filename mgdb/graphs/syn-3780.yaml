id: syn-3780
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 900
nodes:
- {id: 0, label: ARM_B, length: 0.17044074724040628, volume: 0.08569202804466372,
  height: 0.7708719851576994}
- {id: 1, label: LEG_B, length: 0.20804866802336672, volume: 0.13788626330823164,
  height: 0.19095719095719094}
- {id: 2, label: BODY, length: 0.020115324717058417, volume: 0.021552843417294208,
  height: 0.8116883116883117}
- {id: 3, label: HEAD, length: 0.07689006138838413, volume: 0.11152947286419113, height: 0.9155844155844154}
- {id: 4, label: BODY_LEGS, length: 0.1650682333796549, volume: 0.41365878992469485,
  height: 0.6100910583669205}
- {id: 5, label: LEG_A, length: 0.21085501202453558, volume: 0.13619839002856401,
  height: 0.18056504898610157}
- {id: 6, label: ARM_A, length: 0.14858195322659398, volume: 0.09348221241236043,
  height: 0.7602397602397603}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
