id: syn-2614
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16911815050144158, volume: 0.09418311633767325,
  height: 0.7110339506172839}
- {id: 1, label: LEG_B, length: 0.27829934252355193, volume: 0.24601007979840406,
  height: 0.2906995884773662}
- {id: 2, label: BODY, length: 0.020651800677260804, volume: 0.02698446031079379,
  height: 0.7839506172839505}
- {id: 3, label: HEAD_UPARM, length: 0.08836852925504265, volume: 0.16820663586728266,
  height: 0.9012345679012345}
- {id: 4, label: LOWBODY, length: 0.06810919316616466, volume: 0.14405711885762285,
  height: 0.6845972957084068}
- {id: 5, label: ARM_A, length: 0.10149108406057107, volume: 0.06457370852582948,
  height: 0.7359396433470506}
- {id: 6, label: LEG_A, length: 0.2739618998159673, volume: 0.25598488030239397, height: 0.30634694523583417}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
