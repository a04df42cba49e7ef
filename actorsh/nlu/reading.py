"""Read the feelings, the gait request and the degree of one line, in the order that lets each claim its words.

1. kaomoji (``expressions.tsv``, found anywhere in the text) claim their characters;
2. the lexicon, learned words and idioms resolve content units (the *strong* phase of
   :func:`~actorsh.nlu.resolve.resolve_units`): 肩を落として stays a feeling;
3. gait requests (:func:`~actorsh.nlu.gait.find_gait`) claim what is left of their words
   (胸を張って is a posture, not ML-Ask's pride), then degree words
   (:func:`~actorsh.nlu.degree.find_degree`);
4. situation cues (``events.tsv``) and ML-Ask (the *weak* phase) read the rest.

What nobody understood decides the reply: a word in a feeling's place (副詞, 形状詞, an
unknown word, a verb or adjective before そう/ながら/感じ/歩く) is asked about in its
dictionary form; an unknown request (〜して) is out of scope; a statement or question is small
talk. Never a particle, a stem or a symbol.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

from actorsh.nlu.acts import Acts
from actorsh.nlu.degree import Degree, find_degree
from actorsh.nlu.gait import GaitRequest, find_actions, find_gait
from actorsh.nlu.mentions import CUE, STRONG, WEAK, Feeling, Mention, decide
from actorsh.nlu.mlask_index import MlaskIndex
from actorsh.nlu.phrase_match import Sig, ruleset
from actorsh.nlu.resolve import Hit, LearnedIndex, WordIndex, event_votes, full_hits, resolve_units
from actorsh.nlu.tables import Tables
from actorsh.nlu.tokenize import Token
from actorsh.nlu.phrases import STOP_LEMMAS
from actorsh.nlu.units import Unit, analyse, candidates

EXCESS_FACTOR = 1.3
"""悲しすぎる: the feeling ×1.3; 落ち込みすぎないで: ÷1.3 (not too much)."""
_MANNER_AFTER = frozenset({"そう", "気", "げ", "様", "よう", "みたい", "ぽい", "っぽい", "ながら", "感じ", "様子", "風",
                           "歩く", "為る", "つつ"})
_LETTERS_RE = re.compile(r"[ぁ-ゖァ-ヺ一-鿿々]")
_LATIN_RE = re.compile(r"^[A-Za-z]+$")
_STATEMENT_ENDINGS = frozenset({"ね", "よ", "な", "なあ", "なぁ", "わ", "ぞ", "さ", "かな"})
_MIXING = frozenset({"半々", "半分半分", "入り交じる", "入り混じる", "混ざる", "交ざる", "混じる", "交じる", "ない交ぜ"})
"""Words saying feelings are mixed: the line names them all (asked which)."""
_KANA_PIECE_RE = re.compile(r"^[ぁ-ゖァ-ヺー]+$")


@dataclass
class Reading:
    """Everything :func:`read_feelings` found (see the module docstring)."""

    feeling: Feeling
    degree: Degree
    gait: GaitRequest
    mentions: list[Mention] = field(default_factory=list)
    unresolved: list[Unit] = field(default_factory=list)
    askable: str | None = None
    request: bool = False
    statement: bool = False
    postures: tuple[Mention, ...] = ()
    """Feeling words read as postures (胸を張って): their feeling, for a line with no walk shown."""
    verdict: Degree = field(default_factory=Degree)
    """Degree words right before the verdict (ちょいズレ, かなり違う): how far off the walk is, never
    how much of the feeling (:attr:`degree` holds the others)."""

    @property
    def unknown(self) -> bool:
        """Content words are left that nothing understood."""
        return bool(self.unresolved)

    def trace(self) -> dict[str, Any]:
        """The ``feelings`` step of ``actorsh lookup``."""
        return {"step": "feelings", "mentions": [
            {"surface": m.surface, "basics": list(m.basics), "word": m.word, "match": m.match, "strength": m.strength,
             "negated": m.negated, "double": m.double, "compared": m.compared, "preferred": m.preferred}
            for m in self.mentions], "feeling": self.feeling.kind, "basic": self.feeling.basic,
            "choices": list(self.feeling.choices), "excluded": list(self.feeling.excluded),
            "degree": {"words": list(self.degree.words), "factor": self.degree.factor},
            "gait": dict(self.gait.changes), "actions": [a.param for a in self.gait.actions],
            "unresolved": [u.surface for u in self.unresolved], "askable": self.askable}


def _offsets(tokens: Sequence[Token], text: str) -> list[tuple[int, int]]:
    spans, cursor = [], 0
    for token in tokens:
        start = text.find(token.surface, cursor)
        if start < 0:
            spans.append((cursor, cursor))
            continue
        spans.append((start, start + len(token.surface)))
        cursor = start + len(token.surface)
    return spans


_WORDS_ONLY_RE = re.compile(r"^[ぁ-ゖァ-ヺー一-鿿々、。！？!?\s]*$")


def _kaomoji(tokens: Sequence[Token], text: str, tables: Tables) -> tuple[list[Mention], set[int]]:
    if _WORDS_ONLY_RE.match(text):  # no symbol or letter: no kaomoji to look for
        return [], set()
    found: list[Mention] = []
    chars: set[int] = set()
    for entry in sorted(tables.kaomoji, key=lambda e: -len(e.text)):  # (#ﾟДﾟ) angry before ﾟДﾟ fear
        start = text.find(entry.text)
        if start >= 0 and not chars.intersection(range(start, start + len(entry.text))):
            found.append(Mention(entry.basics, None, "kaomoji", entry.text, CUE, weight=entry.weight))
            chars.update(range(start, start + len(entry.text)))
    if not found:
        return [], set()
    positions = {i for i, (a, b) in enumerate(_offsets(tokens, text)) if b > a and chars.intersection(range(a, b))}
    return found, positions


def _negated_phrase(tokens: Sequence[Token], hit: Hit) -> str:
    """The typed phrase up to its negation and the auxiliaries after it (嬉しくなさそう)."""
    end = max((u.negation_end for u in hit.units if u.negation_end is not None), default=hit.units[-1].last)
    while end + 1 < len(tokens) and (tokens[end + 1].pos in ("助動詞", "接尾辞") or tokens[end + 1].pos2 == "助動詞語幹"):
        end += 1
    head = "".join(t.surface for t in tokens[hit.units[0].first : end])
    last = tokens[end]
    if last.pos == "動詞" and last.orth_base and end + 1 < len(tokens) and tokens[end + 1].surface in ("て", "で"):
        return head + last.orth_base  # a verb of taking out: 『…は消す』, never 『…は消し』
    return head + last.surface


def _mention(hit: Hit, strength: int, tokens: Sequence[Token], typed: str = "") -> Mention:
    r = hit.resolution
    basics = (r.basic,) if r.basic else tuple(r.choices)
    units = hit.units
    surface = _negated_phrase(tokens, hit) if hit.negated else hit.surface
    if not hit.negated and len(units) == 1:
        surface = dictionary_form(units[0], tokens)  # 『引く』, never 『引い』
    if not _LETTERS_RE.search(surface):  # a piece of a kaomoji: quote the whole line, never 『́』
        surface = typed or "".join(t.surface for t in tokens)
    return Mention(basics or ("joy", "sad", "angry", "fear"), r.word, r.match, surface, strength,
                   negated=hit.negated, double=any(u.double_negated for u in units),
                   compared=any(u.compared for u in units), preferred=any(u.preferred for u in units),
                   factor={1: EXCESS_FACTOR, -1: 1 / EXCESS_FACTOR}.get(units[-1].excess, 1.0))


def _covered(units: Sequence[Unit]) -> set[int]:
    return {i for u in units for i in range(u.first, u.last + 1)}


def _broken(token: Token) -> bool:
    """A kana piece UniDic could not read as a word (きょ|どっ|てる: 記号 or unknown)."""
    return bool(_KANA_PIECE_RE.match(token.surface)) and (token.unknown or token.pos in ("記号", "補助記号"))


def dictionary_form(unit: Unit, tokens: Sequence[Token]) -> str:
    """What to quote for a unit: 踏ま → 踏む, 当たっ → 当たる; nouns and adverbs as typed; a word
    UniDic broke into pieces (きょどってる) as the whole piece typed, never a fragment (『とる』)."""
    first, last = unit.first, unit.last
    while first > 0 and _broken(tokens[first - 1]):
        first -= 1
    while last + 1 < len(tokens) and (_broken(tokens[last + 1]) or (first < unit.first and tokens[last + 1].pos == "助動詞")):
        last += 1
    if first < unit.first or last > unit.last:
        return "".join(t.surface for t in tokens[first : last + 1])
    head = tokens[unit.first]
    if unit.first == unit.last and head.pos in ("動詞", "形容詞") and head.orth_base:
        return head.orth_base
    return unit.surface


def _askable(unit: Unit, tokens: Sequence[Token]) -> bool:
    head = tokens[unit.first]
    surface = "".join(t.surface for t in tokens[unit.first : unit.last + 1])
    if head.pos in ("補助記号", "記号", "感動詞") or not _LETTERS_RE.search(surface) or len(surface) < 2:
        return False
    if unit.pos in ("副詞", "形状詞") or (head.unknown and not _LATIN_RE.match(surface)):
        return True
    following = [(t.lemma or t.surface) for t in tokens[unit.last + 1 : unit.last + 4]]
    surfaces = [t.surface for t in tokens[unit.last + 1 : unit.last + 4]]
    if unit.pos in ("形容詞", "動詞"):
        return bool(set(following[:3]) & _MANNER_AFTER or set(surfaces[:3]) & _MANNER_AFTER)
    if unit.pos == "名詞":
        return len(following) >= 2 and surfaces[0] in ("な", "で", "に") and following[1] in ("感じ", "歩く", "様子")
    return False


def _request(tokens: Sequence[Token], sigs: Sequence[Sig]) -> bool:
    """The line ends in a request of an action (〜して, 〜てみて, 〜てください) other than walking."""
    if not sigs:
        return False
    last = sigs[-1].token
    if (last.lemma or "") in ("歩く", "為る"):
        return False
    tail = [t for t in tokens[sigs[-1].index + 1:]]
    light = bool(tail) and tail[0].lemma == "為る"  # 逆立ちして, スキップして
    if light:
        tail = tail[1:]
    request = bool(tail) and tail[0].surface in ("て", "で") and tail[0].pos == "助詞"
    if last.pos == "名詞":  # 早歩きで is a manner; 逆立ちして a request
        return request and light
    return request and last.pos == "動詞" or (last.c_form or "").startswith("命令")


_ADNOMINAL = frozenset({"た", "だ", "な", "の", "てる", "ていた"})


def _attributive(tokens: Sequence[Token], hit: Hit) -> bool:
    """The feeling word describes a noun after it (楽しみにしてた|ライブ, 怖い|上司) or a hope
    that のに turns (期待してたのに): what someone hoped or was, not how the walk should feel."""
    position = max(_covered(list(hit.units))) + 1
    last: Token | None = tokens[position - 1]
    while position < len(tokens):
        token = tokens[position]
        if token.pos == "名詞" and (token.lemma or token.surface) not in STOP_LEMMAS:
            return last is not None and (last.surface in _ADNOMINAL or (last.c_form or "").startswith("連体")) \
                and last.pos != "名詞"
        if token.pos in ("助詞", "助動詞") or (token.lemma or "") in ("為る", "居る"):
            if token.surface == "のに" or (token.surface == "の" and position + 1 < len(tokens)
                                           and tokens[position + 1].surface == "に" and tokens[position + 1].pos == "助詞"):
                return True  # 期待してたのに裏切られた: the hope, dashed by what follows
            if token.pos2 == "接続助詞" and not (position + 1 < len(tokens) and tokens[position + 1].pos == "助動詞"
                                                or position + 1 < len(tokens) and tokens[position + 1].lemma == "居る"):
                return False  # 悲しくて、…: a clause of its own
            last = token
            position += 1
            continue
        return False
    return False


_CONTRAST = frozenset({"けど", "けれど", "けれども", "だけど", "が", "のに", "ものの", "でも"})


def _contrasted_events(tokens: Sequence[Token], strong_hits: list[Hit], cues: list[tuple[Unit, Any]]) -> set[int]:
    """Units of events (weight 2) that a concessive sets against a feeling named in another clause
    (悲しいけど合格した, 合格したけど寂しい): the line holds both feelings — asked, not one walked."""
    if not strong_hits or not any(t.surface in _CONTRAST and t.pos in ("助詞", "接続詞") for t in tokens):
        return set()
    clauses = {u.clause for h in strong_hits for u in h.units}
    basics = {h.resolution.basic for h in strong_hits} | {b for h in strong_hits for b in h.resolution.choices}
    return {id(unit) for unit, entry in cues if entry.weight >= 2 and unit.clause not in clauses
            and not set(entry.basics) & basics}


def _hopes(mentions: list[Mention], hits: list[Hit], tokens: Sequence[Token]) -> list[Mention]:
    """A line that says what happened (a cue of weight 2): a feeling word describing a noun of
    it (楽しみにしてたライブが中止になった) was the hope, not the outcome — the events decide."""
    kept = [m for hit, m in zip(hits, mentions) if not (m.asserted and _attributive(tokens, hit))]
    return kept + mentions[len(hits):]


def _body_phrase(tokens: Sequence[Token], hit: Hit) -> bool:
    """A posture named by a noun or a verb (胸を張る, 猫背, うつむく), unlike a mimetic manner adverb
    (とぼとぼ, どすどす: the paper's mimetic feeling words stay feelings)."""
    return any(tokens[i].pos in ("動詞", "名詞") for i in _covered(list(hit.units)))


def _content(tokens: Sequence[Token], hit: Hit) -> set[int]:
    """A hit's positions but its manner endings (猫背|っぽく, 猫背|みたい|に): what a gait row must cover."""
    return {i for i in _covered(list(hit.units))
            if tokens[i].pos not in ("接尾辞", "助動詞", "助詞") and tokens[i].pos2 != "助動詞語幹"}


def _postures(tokens: tuple[Token, ...], sigs: Sequence[Sig], clauses: Sequence[int], tables: Tables,
              strong_hits: list[Hit], used: set[int], gait: GaitRequest,
              skip: frozenset[int]) -> tuple[list[Hit], list[Hit], set[int], GaitRequest]:
    """Feeling words that ``gait.tsv`` reads whole and that name a posture (胸を張って, 猫背,
    肩をすくめて, うつむいて) describe the body: a gait request on the current feeling, not a
    feeling. A body idiom whose dictionary sense is a feeling (肩を落とす, うなだれる: no gait row)
    and a mimetic manner word (とぼとぼ, どすどす) stay feelings; so does an entry whose key holds the negation
    (地に足がつかない: restless, though 地に足がついた is a gait request).

    Returns the feeling hits left, the posture hits (their feeling is the fallback when no walk is
    shown), the sig positions used and the gait request with the postures' changes."""
    starts = ruleset(tables, "gait:phrase")
    maybe = [h for h in strong_hits if _body_phrase(tokens, h) and not h.resolution.negation_included and any(
        starts.starting(s.keys) for s in sigs if s.index in _covered(list(h.units)))]
    if not maybe:  # most feeling words start no gait phrase: no second gait reading
        return strong_hits, [], used, gait
    whole = find_gait(tokens, sigs, clauses, tables, {k for k, s in enumerate(sigs) if s.index in skip},
                      actions=False)
    postures = [h for h in maybe if _content(tokens, h) <= whole.positions]
    if not postures:
        return strong_hits, [], used, gait
    feelings = [h for h in strong_hits if h not in postures]
    kept = _covered([u for h in feelings for u in h.units])
    used = {k for k, s in enumerate(sigs) if s.index in skip or s.index in kept}
    return feelings, postures, used, find_gait(tokens, sigs, clauses, tables, used, actions=False)


def read_feelings(tokens: tuple[Token, ...], sigs: Sequence[Sig], clauses: Sequence[int], tables: Tables,
                  index: WordIndex, learned: LearnedIndex, mlask: Callable[[], MlaskIndex], text: str,
                  acts: Acts, typed: str = "") -> Reading:
    """Read one line (module docstring); ``acts`` are its control phrases (their words are taken);
    ``typed`` is the line as typed (quoted whole when a kaomoji is asked about)."""
    actions = find_actions(tokens, sigs, tables)  # 踊って: a request, before 踊るように may read it
    skip = (acts.judged if acts.weak else acts.positions) | {sigs[i].index for _, span in actions for i in span}
    kaomoji, kaomoji_positions = _kaomoji(tokens, text, tables)
    shout = tables.exclamations.get(text.rstrip("!?！？。、~ー…."))  # わーい, ぐすん: a whole line only
    if shout is not None:
        kaomoji.append(Mention(shout.basics, None, "idiom", shout.text, STRONG))
        kaomoji_positions |= set(range(len(tokens)))
    stop = tables.fillers
    analysis = analyse(tokens, skip, quiet=frozenset(kaomoji_positions), degree_words=tables.degree_words,
                       stop_words=stop, aliases=tables.dialect)
    idioms = full_hits(tokens, analysis.units, tables, index)  # 頭に来た: with its light verb
    in_idioms = _covered([u for h in idioms for u in h.units])
    units = [u for u in candidates(analysis) if not _covered([u]) & in_idioms]
    strong_hits, rest = resolve_units(tokens, units, index, learned, mlask, "strong")
    strong_hits = idioms + strong_hits
    strong_positions = _covered([u for h in strong_hits for u in h.units])
    used = {k for k, s in enumerate(sigs) if s.index in skip or s.index in strong_positions
            or s.index in kaomoji_positions}
    gait = find_gait(tokens, sigs, clauses, tables, used, actions=False)
    postures: list[Hit] = []
    if strong_hits:
        strong_hits, postures, used, gait = _postures(tokens, sigs, clauses, tables, strong_hits, used, gait, skip)
        used |= {k for k, s in enumerate(sigs) if s.index in kaomoji_positions}
    if actions:
        gait = GaitRequest(gait.changes, tuple(rule for rule, _ in actions), gait.kept, gait.positions,
                           gait.words, tuple(sigs[span[-1]].index for _, span in actions))
    used |= {k for k, s in enumerate(sigs) if s.index in gait.positions}
    degree = find_degree(sigs, tables, used, tokens)
    verdict = Degree()
    on_verdict = _on_verdict(sigs, tokens, degree, acts)
    if on_verdict:  # 「ちょっと違う。もっと有頂天に」: the ちょっと is the verdict's, the もっと the feeling's
        verdict = find_degree(sigs, tables, {k for k in range(len(sigs)) if k not in on_verdict}, tokens)
        degree = find_degree(sigs, tables, used | on_verdict, tokens)
    claimed = gait.positions | degree.positions | verdict.positions
    remaining = [u for u in rest if not _covered([u]) & claimed]
    votes, cues = event_votes(remaining, tables)
    cue_units = {id(u) for u, _ in cues}
    left = [u for u in remaining if id(u) not in cue_units]
    weak_hits, unresolved = resolve_units(tokens, left, index, learned, mlask, "weak")
    mentions = [_mention(h, STRONG, tokens, typed) for h in strong_hits] + \
        [_mention(h, WEAK, tokens, typed) for h in weak_hits]
    contrasted = _contrasted_events(tokens, strong_hits, cues)
    mentions += [Mention(_PROSPECT if _prospect(tokens, unit, entry.basics) else entry.basics, None, "situation",
                         unit.surface, STRONG if id(unit) in contrasted else CUE, negated=False, weight=entry.weight)
                 for unit, entry in cues] + kaomoji
    if any(entry.weight >= 2 for _, entry in cues):
        mentions = _hopes(mentions, strong_hits + weak_hits, tokens)
    emphatic = any(m.double for m in mentions) and any(  # 「〜ないわけがない」, not 「わけじゃない」
        (t.lemma or "") == "訳" and i + 2 < len(tokens) and tokens[i + 1].surface == "が"
        and (tokens[i + 2].lemma or "") in ("無い", "ない") for i, t in enumerate(tokens))
    if any((t.lemma or "") in _MIXING for t in tokens):  # 不安と期待が半々: every feeling named counts
        mentions = [Mention(m.basics, m.word, m.match, m.surface, STRONG, m.negated, m.double, m.compared,
                            m.preferred, m.weight, m.factor) if m.strength == WEAK and len(m.basics) == 1 else m
                    for m in mentions]
    feeling = decide(mentions, emphatic)
    askable = next((dictionary_form(u, tokens) for u in unresolved if _askable(u, tokens)), None)
    ending = tokens[-1].surface if tokens else ""
    statement = ending in _STATEMENT_ENDINGS or text.rstrip().endswith(("?", "？", "…", "..."))
    posture = [_mention(h, STRONG, tokens, typed) for h in postures]
    return Reading(feeling, degree, gait, mentions, unresolved, askable, _request(tokens, sigs), statement,
                   tuple(m for m in posture if len(m.basics) == 1), verdict)


_PROSPECT = ("fear",)


def _prospect(tokens: Sequence[Token], unit: Unit, basics: tuple[str, ...]) -> bool:
    """A bad outcome (a sad or angry cue) that has not happened yet — marked possible (かも,
    かもしれない), about to be (〜そう), or feared (〜んじゃないか): the prospect of an undesirable
    event is fear (Ortony, Clore & Collins 1988), not the sadness of the event itself."""
    if not basics or any(b not in ("sad", "angry") for b in basics):
        return False
    k, verbs = unit.last + 1, 0  # past the rest of the cue (クビ|を|言い渡さ|れる) and its voice
    while k < len(tokens) and (tokens[k].pos == "助動詞" and (tokens[k].lemma or "") in ("れる", "られる", "せる", "させる")
                               or tokens[k].pos2 == "格助詞" and verbs == 0
                               or tokens[k].pos == "動詞" and verbs == 0 and tokens[k].lemma != "知れる"):
        verbs += tokens[k].pos == "動詞"
        k += 1
    rest = [t.surface for t in tokens[k : k + 5]]
    text = "".join(rest)
    if text.startswith(("かも", "んじゃないか", "のではないか", "んではないか")):
        return True
    return bool(rest) and rest[0] == "そう" and tokens[k].pos == "形状詞"


def _on_verdict(sigs: Sequence[Sig], tokens: Sequence[Token], degree: Degree, acts: Acts) -> set[int]:
    """Positions (into ``sigs``) of degree words standing right before a verdict's words (only
    function words between): they say how far off the walk is (ちょいズレ, かなり違う)."""
    if acts.intent != "feedback" or acts.weak or not acts.positions or not degree.positions:
        return set()
    found: set[int] = set()
    for k, sig in enumerate(sigs):
        if sig.index not in degree.positions:
            continue
        after = sig.index + 1
        while after < len(tokens) and (after in degree.positions or tokens[after].pos in ("助詞", "助動詞", "接頭辞")
                                       and tokens[after].surface not in "、。"):
            after += 1
        if after in acts.positions:
            found.add(k)
    return found
