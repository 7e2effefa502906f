id: syn-4195
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 720
nodes:
- {id: 0, label: ARM_A, length: 0.18804297484383933, volume: 0.10014084507042252,
  height: 0.8507439062994621}
- {id: 1, label: LEG_A, length: 0.22642801715585611, volume: 0.22873239436619713,
  height: 0.2744282744282744}
- {id: 2, label: LOWBODY, length: 0.09339080587870324, volume: 0.20676056338028168,
  height: 0.5966880341880342}
- {id: 3, label: BODY, length: 0.02451468043562766, volume: 0.02605633802816901, height: 0.7232905982905983}
- {id: 4, label: HEAD, length: 0.08614294936293429, volume: 0.12112676056338027, height: 0.8397435897435898}
- {id: 5, label: LEG_B, length: 0.22346120826659827, volume: 0.2490140845070422, height: 0.25}
- {id: 6, label: ARM_B, length: 0.15801936405644107, volume: 0.06816901408450703,
  height: 0.7564102564102569}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
