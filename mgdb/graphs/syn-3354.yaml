id: syn-3354
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.16880883844597427, volume: 0.091359990202682, height: 0.7571428571428573}
- {id: 1, label: HEAD, length: 0.11057918703399476, volume: 0.12148674300410262, height: 0.9163192376414533}
- {id: 2, label: BODY, length: 0.07071486224143443, volume: 0.17580062457902146, height: 0.6647640791476408}
- {id: 3, label: ARM_A, length: 0.059580189814176766, volume: 0.08033800747045496,
  height: 0.8567351598173516}
- {id: 4, label: LEG_B, length: 0.22225137387763036, volume: 0.24125895536096992,
  height: 0.2772483621203097}
- {id: 5, label: LEG_A, length: 0.2095506545564896, volume: 0.25405670197783353, height: 0.3147640791476409}
- {id: 6, label: UNLABELED, length: 0.016171659934842257, volume: 0.0010409650358214437,
  height: 0.9897260273972602}
- {id: 7, label: ARM_B, length: 0.10403488941269554, volume: 0.030861551650235745,
  height: 0.9646118721461185}
- {id: 8, label: UNLABELED, length: 0.03830834468276191, volume: 0.0037964607188782067,
  height: 0.9802130898021307}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 7]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 7]
- [4, 5]
- [6, 7]
- [6, 8]
- [7, 8]
