#!/usr/bin/python3
"""Recognition rules studied on `speech_train --scores-csv` dumps (docs/speech.md, sixth round).

The rule is chosen on the validation voices exactly as speech_evaluation.cpp's
choose_rule_on_validation does (template weight, combined threshold, confidence threshold and
cohort; the most accurate rule rejecting >= 0.90 of the validation voices' unknown words), then
applied to the held-out voices. Beyond that it tries what the C++ does not ship: ensembles
(the mean of several models' normalised errors and template distances; the models must be
evaluated on the same corpus), per-word thresholds, a rejection target met in every validation
accent, other targets.

  rules_from_scores.py c3.csv                      # one model, as shipped
  rules_from_scores.py c1.csv c2.csv c3.csv        # each, and every ensemble of them
  rules_from_scores.py --variants c3.csv           # per-word thresholds, worst accent, targets
Needs numpy (Debian: python3-numpy)."""
import csv, sys, numpy as np

LISTED = "en-gb-x-gbcwmd+m1,en-gb-x-gbcwmd+f2,en-gb-x-gbcwmd+m7,en-029+m3,en-029+f1,en-029+f4,en-gb+m7,en-us+f4,en-gb-scotland+m7,en-gb-x-rp+f4".split(",")

def load(path):
    sets = {}
    for row in csv.reader(open(path)):
        s, voice, right = row[0], row[1], int(row[2])
        values = [float(x) for x in row[3:]]
        # Since the thirteenth round a last column holds the nearest filler's distance.
        filler = values.pop() if len(values) % 2 else float('inf')
        v = np.array(values).reshape(-1, 2)
        sets.setdefault(s, []).append((voice, right, v, filler))
    out = {}
    for s, rows in sets.items():
        out[s] = dict(voice=[r[0] for r in rows], right=np.array([r[1] for r in rows]),
                      err=np.array([r[2][:, 0] for r in rows]), td=np.array([r[2][:, 1] for r in rows]),
                      filler=np.array([r[3] for r in rows]))
    return out

def ensemble(models, members=None):
    """Mean of the members' errors and template distances (same utterance order required)."""
    out = {}
    for s in models[0]:
        for m in models[1:]:
            if m.get(s) is None or m[s]['voice'] != models[0][s]['voice'] or \
                    not (m[s]['right'] == models[0][s]['right']).all():
                sys.exit('an ensemble needs the scores of one corpus and vocabulary, utterance '
                         'by utterance: the %s rows differ; evaluate every model on the same '
                         'corpus' % s)
        out[s] = dict(voice=models[0][s]['voice'], right=models[0][s]['right'],
                      err=np.mean([m[s]['err'] for m in models], axis=0),
                      td=np.mean([m[s]['td'] for m in models], axis=0))
    return out

def combined(d, w):
    if w == 0: return d['err']
    return d['err'] + w * d['td']

def choice(d, w, cohort):
    c = combined(d, w)
    word = c.argmin(axis=1)
    best = c[np.arange(len(c)), word]
    others = np.sort(np.where(np.eye(c.shape[1], dtype=bool)[word], np.inf, c), axis=1)[:, :cohort]
    conf = 1 - best / (others.mean(axis=1) + 1e-12)
    return word, best, conf

WEIGHTS = [0, 0.25, 0.5, 1, 2, 4, 8, 16, 64, 1e6]
COHORTS = [1, 2, 3, 5]

def choose_rule(vk, vu, weights=WEIGHTS, cohorts=COHORTS, target=0.90, per_word=False, worst_group=None):
    groups = None
    if worst_group:
        keys = np.array([worst_group(v) for v in vu['voice']])
        groups = [keys == g for g in sorted(set(keys))]
    best, best_key = None, None
    for cohort in cohorts:
        for w in weights:
            kw, ks, kc = choice(vk, w, cohort)
            uw, us, uc = choice(vu, w, cohort)
            right = kw == vk['right']
            if per_word:
                thr_sets = []
                for q in range(50, 101, 2):
                    thr = np.full(vk['err'].shape[1], np.inf)
                    for word in range(len(thr)):
                        s = ks[(vk['right'] == word) & right]
                        if len(s): thr[word] = np.quantile(s, q / 100, method='lower') if q < 100 else s.max()
                    thr_sets.append(('pw%d' % q, thr))
            else:
                srt = np.sort(ks)
                thr_sets = [('none', np.inf)] + [(q, srt[int(q / 100 * (len(srt) - 1))]) for q in range(40, 101)]
            for tname, thr in thr_sets:
                kt = thr[kw] if per_word else thr
                ut = thr[uw] if per_word else thr
                for step in range(81):
                    conf = 0.005 * step
                    ka = (ks <= kt) & ((conf == 0) | (kc >= conf))
                    ua = (us <= ut) & ((conf == 0) | (uc >= conf))
                    acc = (right & ka).mean(); rej = 1 - ua.mean()
                    targeted = rej if groups is None else min(1 - ua[g].mean() for g in groups)
                    reaches = targeted >= target
                    # as speech_train --validation-rejection-per-accent: short of the target,
                    # the share asked of (every accent's) rises first
                    key = (reaches, acc, rej) if reaches else (reaches, targeted, acc)
                    if best_key is None or key > best_key:
                        best_key = key
                        best = dict(weight=w, cohort=cohort, threshold=thr, tname=tname, conf=conf,
                                    val_acc=acc, val_rej=rej, val_known_rej=1 - ka.mean())
    return best

def apply(rule, d):
    word, score, conf = choice(d, rule['weight'], rule['cohort'])
    thr = rule['threshold'][word] if isinstance(rule['threshold'], np.ndarray) else rule['threshold']
    acc = (score <= thr) & ((rule['conf'] == 0) | (conf >= rule['conf']))
    return word, acc

def held_out(rule, d, listed=LISTED):
    k, u = d['known'], d['unknown']
    kw, ka = apply(rule, k)
    uw, ua = apply(rule, u)
    right = kw == k['right']
    lst = np.array([any(v == l or v.startswith(l + '-') for l in listed) for v in k['voice']])
    return dict(acc=(right & ka).mean(), without=right.mean(), rej_unknown=1 - ua.mean(),
                rej_known=1 - ka.mean(), listed=(right & ka)[lst].mean(), listed_without=right[lst].mean())

def report(name, d, **kw):
    r = choose_rule(d['validation_known'], d['validation_unknown'], **kw)
    r['name'] = name
    h = held_out(r, d)
    thr = r['tname'] if isinstance(r['threshold'], np.ndarray) else ('none' if np.isinf(r['threshold']) else '%.2f' % r['threshold'])
    print('%-28s val %.3f (rej %.3f) | held %.3f without %.3f unk %.3f known-rej %.3f listed %.3f (%.3f) | w %g thr %s conf %.3f coh %d' % (
        name, r['val_acc'], r['val_rej'], h['acc'], h['without'], h['rej_unknown'], h['rej_known'], h['listed'], h['listed_without'],
        r['weight'], thr, r['conf'], r['cohort']))
    return r, h

def accent(voice):
    return voice.split('+')[0]

if __name__ == '__main__':
    import itertools, os
    variants = '--variants' in sys.argv
    paths = [a for a in sys.argv[1:] if not a.startswith('--')]
    models = {os.path.basename(p).rsplit('.', 1)[0]: load(p) for p in paths}
    for name, d in models.items():
        report(name + ' weights to 4', d, weights=[0, 0.25, 0.5, 1, 2, 4, 1e6])
        report(name, d)
        if variants:
            report(name + ' per-word thresholds', d, per_word=True)
            report(name + ' every accent 0.90', d, worst_group=accent)
            for target in [0.93, 0.95, 0.97]:
                report(name + ' target %.2f' % target, d, target=target)
    for size in range(2, len(models) + 1):
        for combo in itertools.combinations(sorted(models), size):
            d = ensemble([models[n] for n in combo])
            report('+'.join(combo), d)
            if variants:
                report('+'.join(combo) + ' every accent 0.90', d, worst_group=accent)
