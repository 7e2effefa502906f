id: syn-0089
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 0
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1532414675681525, volume: 0.09430195054523115, height: 0.8146296296296295}
- {id: 1, label: BODY, length: 0.09093392252428432, volume: 0.20457686991245586, height: 0.6669753086419755}
- {id: 2, label: LEG_B, length: 0.25067754466925846, volume: 0.23621563507909693,
  height: 0.27283249158249157}
- {id: 3, label: HEAD, length: 0.08923530506065203, volume: 0.15297189371832284, height: 0.8949652777777777}
- {id: 4, label: ARM_A, length: 0.1457408921652299, volume: 0.08785132852096453, height: 0.8413848631239937}
- {id: 5, label: LEG_A, length: 0.23242630005665263, volume: 0.22223928735985254,
  height: 0.26496554694229113}
- {id: 6, label: UNLABELED, length: 0.0377445679557699, volume: 0.0018430348640761788,
  height: 0.8915343915343916}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [4, 6]
