id: syn-0754
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.16733169929340286, volume: 0.09806378132118451,
  height: 0.7816993464052285}
- {id: 1, label: LOWBODY, length: 0.0766123816269029, volume: 0.16674259681093395,
  height: 0.5823529411764706}
- {id: 2, label: BODY, length: 0.02596002828577147, volume: 0.030865603644646925,
  height: 0.6768627450980391}
- {id: 3, label: HEAD, length: 0.07920898258634912, volume: 0.11571753986332574, height: 0.7761689291101056}
- {id: 4, label: LEG_B, length: 0.2693066175614715, volume: 0.26150341685649203, height: 0.23186274509803928}
- {id: 5, label: ARM_A, length: 0.1613300127455489, volume: 0.08143507972665148, height: 0.8527903469079938}
- {id: 6, label: LEG_A, length: 0.22025027790055327, volume: 0.24567198177676539,
  height: 0.39167862266857967}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
