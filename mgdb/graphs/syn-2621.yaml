id: syn-2621
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 0
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1605271115333805, volume: 0.10693400167084378, height: 0.8294924554183813}
- {id: 1, label: LEG_B, length: 0.25333150830057993, volume: 0.24394319131161238,
  height: 0.280943336498892}
- {id: 2, label: BODY, length: 0.07996056687526522, volume: 0.1908939014202172, height: 0.6908738804163641}
- {id: 3, label: UNLABELED, length: 0.012297675402915232, volume: 0.009398496240601505,
  height: 0.8024691358024693}
- {id: 4, label: HEAD, length: 0.07568570120851437, volume: 0.12593984962406016, height: 0.9074074074074074}
- {id: 5, label: ARM_A, length: 0.13914410960777696, volume: 0.07758980785296575,
  height: 0.857391579613802}
- {id: 6, label: LEG_A, length: 0.23780899118870377, volume: 0.24300334168755225,
  height: 0.2786008230452675}
- {id: 7, label: UNLABELED, length: 0.04124433588286395, volume: 0.002297410192147034,
  height: 0.9035208047553728}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 7]
