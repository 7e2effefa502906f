id: syn-2666
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.25513770620036824, volume: 0.25107204116638077,
  height: 0.27594026116193604}
- {id: 1, label: ARM_B, length: 0.17605309472677677, volume: 0.10388078902229846,
  height: 0.8452935694315005}
- {id: 2, label: LOWBODY, length: 0.0722452313947684, volume: 0.17292024013722126,
  height: 0.6489463601532567}
- {id: 3, label: BODY, length: 0.011561398441944353, volume: 0.01650943396226415,
  height: 0.7471264367816092}
- {id: 4, label: LEG_A, length: 0.2618155198833043, volume: 0.2577186963979417, height: 0.26223106395520185}
- {id: 5, label: HEAD, length: 0.07615777760479275, volume: 0.11117066895368782, height: 0.8448275862068966}
- {id: 6, label: ARM_A, length: 0.14702927174804525, volume: 0.08672813036020584,
  height: 0.7169008088548318}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
