id: syn-1813
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1638391509597836, volume: 0.10172055208924183, height: 0.6859925788497215}
- {id: 1, label: LEG_B, length: 0.26692655954673, volume: 0.23927018339950842, height: 0.258008658008658}
- {id: 2, label: HEAD, length: 0.08742439420695554, volume: 0.13064851578748346, height: 0.9017857142857142}
- {id: 3, label: BODY, length: 0.09058920351238808, volume: 0.18415579504632257, height: 0.6820887445887445}
- {id: 4, label: LEG_A, length: 0.23821024402756458, volume: 0.23945925505766688,
  height: 0.45689817428947865}
- {id: 5, label: ARM_A, length: 0.15301044774657807, volume: 0.10474569861977691,
  height: 0.7046657046657046}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
