"""`voiceplan transcribe` and `voiceplan speak`: the speech front end from the command line."""
from __future__ import annotations

import argparse

from voiceplan.asr.models import packaged_models


def register(subparsers: argparse._SubParsersAction) -> None:
    known = "|".join(packaged_models())
    tr = subparsers.add_parser(
        "transcribe", help="transcribe a short spoken command into four hypotheses",
        description="Transcribe a WAV file with Whisper; prints the hypotheses numbered from 0, likeliest first.",
    )
    tr.add_argument("file", metavar="FILE.wav", help="audio file (WAV, FLAC or OGG; any rate, mono or stereo)")
    tr.add_argument("--asr", default="tiny", metavar="NAME",
                    help="recogniser settings from conf/asr/NAME.yaml (tiny | base); the options below override them")
    tr.add_argument("--model", help=f"{known}, a CTranslate2 model directory, or a hub id")
    tr.add_argument("--diverse", action=argparse.BooleanOptionalAction, default=None,
                    help="diverse beam search (Vijayakumar et al. 2016)")
    tr.add_argument("--diversity-penalty", type=float, help="Hamming diversity weight (with --diverse)")
    tr.add_argument("--beam-size", type=int)
    tr.add_argument("--num-hypotheses", type=int, default=4)
    tr.add_argument("--threads", type=int, help="CPU threads (default: the settings' cpu_threads)")
    tr.add_argument("--cache-dir", help="where assembled models are kept (default $VOICEPLAN_CACHE or ~/.cache/voiceplan)")
    tr.set_defaults(func=_transcribe)

    sp = subparsers.add_parser(
        "speak", help="synthesise a command to a 16 kHz WAV with espeak-ng",
        description="Speak TEXT with espeak-ng into a 16 kHz mono WAV, optionally with noise at a given SNR.",
    )
    sp.add_argument("text", metavar="TEXT")
    sp.add_argument("-o", "--output", required=True, metavar="OUT.wav")
    sp.add_argument("--snr", type=float, default=None, metavar="DB", help="add noise at this signal-to-noise ratio")
    sp.add_argument("--noise", choices=["white", "pink"], default="white")
    sp.add_argument("--seed", type=int, default=0, help="noise seed")
    sp.add_argument("--voice", default="en-us", help="espeak-ng voice")
    sp.add_argument("--rate", type=int, default=160, help="words per minute")
    sp.set_defaults(func=_speak)


def _transcribe(args: argparse.Namespace) -> int:
    from voiceplan.asr.recognize import RecognitionError
    from voiceplan.asr.settings import asr_settings, recognizer as make_recognizer
    from voiceplan.asr.speech import SpeechError, read_audio

    try:
        audio = read_audio(args.file)  # before loading a model: bad input fails fast
    except SpeechError as exc:
        raise RecognitionError(str(exc)) from None
    recognizer = make_recognizer(asr_settings(args.asr), model=args.model, beam_size=args.beam_size,
                                 diverse=args.diverse, diversity_penalty=args.diversity_penalty,
                                 num_hypotheses=args.num_hypotheses, cpu_threads=args.threads,
                                 cache_dir=args.cache_dir)
    for i, text in enumerate(recognizer.transcribe_audio(audio, source=args.file).hypotheses):
        print(f"{i}. {text}")  # same numbering as `voiceplan noise`
    return 0


def _speak(args: argparse.Namespace) -> int:
    from voiceplan.asr.speech import speak_to_wav

    path = speak_to_wav(args.text, args.output, snr_db=args.snr, noise=args.noise, seed=args.seed,
                        voice=args.voice, rate_wpm=args.rate)
    print(path)
    return 0
