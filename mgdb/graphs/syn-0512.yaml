id: syn-0512
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18402259108957042, volume: 0.1038612199216564, height: 0.7226702508960573}
- {id: 1, label: LEG_B, length: 0.23206354727446937, volume: 0.2226077224398433, height: 0.2777777777777778}
- {id: 2, label: BODY, length: 0.07912679443258527, volume: 0.20872971460548403, height: 0.6605902777777778}
- {id: 3, label: HEAD, length: 0.08170062890368528, volume: 0.12266368214885282, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.23906384721011922, volume: 0.23805260212646895,
  height: 0.26697530864197516}
- {id: 5, label: ARM_A, length: 0.18402259108957042, volume: 0.10408505875769446,
  height: 0.7226702508960573}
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
