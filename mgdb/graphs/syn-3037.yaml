id: syn-3037
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18244114702858882, volume: 0.10930644292202293,
  height: 0.8697205977907734}
- {id: 1, label: LEG_B, length: 0.23507172170332866, volume: 0.26610730505734737,
  height: 0.28074988568815723}
- {id: 2, label: BODY, length: 0.06277821456369045, volume: 0.14663998152567162, height: 0.6983024691358026}
- {id: 3, label: HEAD, length: 0.13647448462690856, volume: 0.13278423523978136, height: 0.9408903853348298}
- {id: 4, label: LEG_A, length: 0.2007932850488947, volume: 0.24008929258717573, height: 0.47960279119699406}
- {id: 5, label: ARM_A, length: 0.18244114702858882, volume: 0.10507274266800093,
  height: 0.8697205977907734}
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
