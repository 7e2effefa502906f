id: syn-4355
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_B, length: 0.18799899650171767, volume: 0.08953275907073872,
  height: 0.8695996829171622}
- {id: 1, label: HEAD, length: 0.07295374378757166, volume: 0.11158966327329681, height: 0.8218390804597699}
- {id: 2, label: BODY_LEGS, length: 0.14948997183010254, volume: 0.3825371965544245,
  height: 0.5689655172413793}
- {id: 3, label: UNLABELED, length: 0.015373341582711184, volume: 0.006525711302531977,
  height: 0.735632183908046}
- {id: 4, label: LEG_B, length: 0.19882859006771264, volume: 0.16209866875489432,
  height: 0.20175438596491224}
- {id: 5, label: ARM_A, length: 0.1789050303820053, volume: 0.09331767162620727, height: 0.8237547892720307}
- {id: 6, label: LEG_A, length: 0.1964503258481791, volume: 0.15439832941790657, height: 0.21296296296296294}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [4, 6]
