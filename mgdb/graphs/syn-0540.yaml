id: syn-0540
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18645275404173065, volume: 0.10348693799753335,
  height: 0.812758906379453}
- {id: 1, label: BODY, length: 0.08000902532029824, volume: 0.1902679672609037, height: 0.564319248826291}
- {id: 2, label: HEAD, length: 0.0893362142724253, volume: 0.12467765444556564, height: 0.7948943661971831}
- {id: 3, label: LEG_B, length: 0.2272511973203744, volume: 0.24587958291288262, height: 0.2320237212750185}
- {id: 4, label: ARM_A, length: 0.19109099991758452, volume: 0.10393541876892029,
  height: 0.6233530213539301}
- {id: 5, label: LEG_A, length: 0.22585980912758694, volume: 0.2317524386141944, height: 0.23187907935417376}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
