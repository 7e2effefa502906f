id: syn-1881
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.18763690290205656, volume: 0.15475390962294924,
  height: 0.7403909222091041}
- {id: 1, label: LEG_B, length: 0.20519300535608317, volume: 0.18756595989638297,
  height: 0.44629973201401774}
- {id: 2, label: LOWARM_A, length: 0.023381709904330056, volume: 0.024657008538808405,
  height: 0.5741341991341992}
- {id: 3, label: BODY, length: 0.07434778436942853, volume: 0.14506380120886503, height: 0.6878787878787878}
- {id: 4, label: HEAD, length: 0.07286706965990893, volume: 0.1159934759666123, height: 0.9017857142857142}
- {id: 5, label: ARM_A, length: 0.1931852221981678, volume: 0.1580159263167994, height: 0.7351031321619557}
- {id: 6, label: LEG_A, length: 0.24338830561002492, volume: 0.21394991844958264,
  height: 0.25139146567717996}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
