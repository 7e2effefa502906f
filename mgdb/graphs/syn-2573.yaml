id: syn-2573
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16862084016089948, volume: 0.08223201174743025,
  height: 0.5217760180995475}
- {id: 1, label: HEAD, length: 0.0697003627902233, volume: 0.10530732116635201, height: 0.7163461538461539}
- {id: 2, label: BODY, length: 0.014951320393492725, volume: 0.012166981329976925,
  height: 0.6335470085470086}
- {id: 3, label: LOWBODY, length: 0.08598128969377923, volume: 0.22005454164044475,
  height: 0.5291835357624831}
- {id: 4, label: ARM_A, length: 0.19845075925310465, volume: 0.1090832808894483, height: 0.8124198717948719}
- {id: 5, label: LEG_B, length: 0.24218816487424147, volume: 0.24743024963289284,
  height: 0.21826923076923077}
- {id: 6, label: LEG_A, length: 0.2201072628342592, volume: 0.22372561359345502, height: 0.22095761381475668}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
