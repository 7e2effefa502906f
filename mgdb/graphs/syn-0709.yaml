id: syn-0709
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10516723385040014, volume: 0.08748236242693005,
  height: 0.643640350877193}
- {id: 1, label: LEG_A, length: 0.24325032664264926, volume: 0.2516629711751663, height: 0.2534113060428851}
- {id: 2, label: BODY, length: 0.07796278942139091, volume: 0.12205200564402338, height: 0.5802968960863697}
- {id: 3, label: HEAD_UPARM, length: 0.10754010272068806, volume: 0.16599475912114492,
  height: 0.8586171310629516}
- {id: 4, label: LEG_A, length: 0.10223898345488673, volume: 0.1767788752267688, height: 0.41988304093567264}
- {id: 5, label: ARM_A, length: 0.21608474102665906, volume: 0.1197339246119734, height: 0.5908521303258147}
- {id: 6, label: LEG_B, length: 0.14775582288332573, volume: 0.07629510179399314,
  height: 0.17032163742690062}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
