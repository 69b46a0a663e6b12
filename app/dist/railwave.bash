# bash completion for railwave                             -*- shell-script -*-
#
# Installed as bash-completion/completions/railwave. The subcommands and
# each subcommand's long options are read from the program's own --help
# while completing (it starts in a few milliseconds), and the preset names
# from `railwave presets`, so they cannot drift from the program; only the
# values of the options with a fixed set of words, and which options take
# files or directories, are written here. Uses bash-completion's
# _init_completion when it is loaded and works without it.

# The long options of `railwave [SUB] --help`, one "--name N" a line, N the
# number of values the option takes. An option line is "  --name VALUE...
# text": the names and metavars end at two spaces or at a word of running
# text (`--season summer|winter foundation...` has one space only).
_railwave_options()
{
    "$prog" "$@" --help 2>/dev/null </dev/null | awk '
        /^  -/ {
            n = split(substr($0, 3), w, / /)
            k = 0; cur = 0; values = 0
            for (i = 1; i <= n; i++) {
                if (w[i] == "") break
                if (w[i] ~ /^-/) {
                    cur = 0
                    if (w[i] ~ /^--/) {
                        cur = ++k; opt[k] = w[i]; nv[k] = 0
                        sub(/,$/, "", opt[k])
                    }
                    continue
                }
                if (cur == 0 || w[i] ~ /^[a-z]+[,;.]?$/) break
                nv[cur]++; values++
            }
            # several long options and no metavar (render: "--joints, ...:
            # as for railwave run"): described elsewhere; one value each, as
            # all options but --force, --help and --version take
            for (j = 1; j <= k; j++) print opt[j], (k > 1 && values == 0) ? 1 : nv[j]
        }'
}

# The subcommands: the entries under "Subcommands:" in `railwave --help`.
_railwave_subcommands()
{
    "$prog" --help 2>/dev/null </dev/null | awk '
        /^$/ { under = 0 }
        /^[^ ]/ { under = ($0 == "Subcommands:") }
        under && /^  [a-z]/ { print $1 }'
}

# The preset names of one kind (rails, seasons, tracks, vehicles): the
# entries two spaces in under each heading of `railwave presets`.
_railwave_presets()
{
    "$prog" presets 2>/dev/null </dev/null | awk -v kind="$1" '
        /^[^ ]/ { section = tolower($1) }
        section == kind && /^  [^ ]/ {
            name = $1; sub(/:$/, "", name)
            if (name != "name") print name
        }'
}

# The option a word names, exactly or as the unique prefix getopt accepts,
# as its "--name N" line of table $1.
_railwave_option_of()
{
    local word=${2%%=*} line match='' count=0
    while read -r line; do
        [[ $line ]] || continue
        if [[ ${line%% *} == "$word" ]]; then
            printf '%s\n' "$line"
            return
        fi
        [[ ${line%% *} == "$word"* ]] && match=$line && ((count++))
    done <<<"$1"
    ((count == 1)) && printf '%s\n' "$match"
}

# Adds the words of $1 (whitespace-separated) that start with $cur.
_railwave_words()
{
    local w
    while IFS= read -r w; do
        COMPREPLY+=("$w")
    done < <(compgen -W "$1" -- "$cur")
}

# Adds the files starting with $cur: those matching the pattern $1 and the
# directories (to go down into) when $1 is given, else all.
_railwave_files()
{
    local w
    compopt -o filenames 2>/dev/null
    while IFS= read -r w; do
        COMPREPLY+=("$w")
    done < <(if [[ ${1-} ]]; then
        compgen -f -X "!$1" -- "$cur"
        compgen -d -- "$cur"
    else
        compgen -f -- "$cur"
    fi)
}

_railwave_dirs()
{
    local w
    compopt -o filenames 2>/dev/null
    while IFS= read -r w; do
        COMPREPLY+=("$w")
    done < <(compgen -d -- "$cur")
}

# A comma-separated list (--vehicles A,C,D): the last item from the words
# of $1, and from *.ini files when $2 is set; the items before it kept.
_railwave_list()
{
    local prefix='' item=$cur w
    if [[ $cur == *,* ]]; then
        prefix=${cur%,*}, item=${cur##*,}
    fi
    while IFS= read -r w; do
        COMPREPLY+=("$prefix$w")
    done < <(compgen -W "$1" -- "$item"
        if [[ ${2-} ]]; then
            compgen -f -X '!*.ini' -- "$item"
            compgen -d -- "$item"
        fi)
    compopt -o nospace 2>/dev/null
}

# The values of option $2 of subcommand $1; $3 says which (--snapshot T
# FILE has two). Options not named here take numbers or free text.
_railwave_values()
{
    case $2 in
    --vehicle)
        _railwave_words "$(_railwave_presets vehicles)"
        _railwave_files '*.ini'
        ;;
    --vehicles) _railwave_list "$(_railwave_presets vehicles)" ini ;;
    --track)
        _railwave_words "$(_railwave_presets tracks)"
        _railwave_files '*.ini'
        ;;
    --season) _railwave_words "$(_railwave_presets seasons)" ;;
    --seasons) _railwave_list "$(_railwave_presets seasons)" ;;
    --rail) _railwave_words "$(_railwave_presets rails)" ;;
    --rail-model) _railwave_words 'euler-bernoulli timoshenko' ;;
    --sleepers) _railwave_words 'smeared discrete' ;;
    --method) _railwave_words 'exact fe' ;;
    --model) _railwave_words 'loads vehicle' ;;
    --contact) _railwave_words 'hertz linear' ;;
    --support) _railwave_words 'linear tensionless hardening' ;;
    --track-class) _railwave_words 'FRA1 FRA2 FRA3 FRA4 FRA5 FRA6' ;;
    --irregularity) _railwave_files '*.csv' ;;
    --summary) _railwave_files ;;
    --format)
        if [[ $1 == modes ]]; then
            _railwave_words 'text csv json'
        else
            _railwave_words 'csv json'
        fi
        ;;
    --camera) _railwave_words 'side perspective follow' ;;
    --supersample) _railwave_words '1 2' ;;
    --scenario) _railwave_files '*.ini' ;;
    --out)
        if [[ $1 == render ]]; then
            _railwave_dirs
        else
            _railwave_files
        fi
        ;;
    --record-dir) _railwave_dirs ;;
    --apng | --png | --font | --gif | --mp4 | --stats) _railwave_files ;;
    --snapshot) (($3 == 2)) && _railwave_files ;;
    esac
}

# Without bash-completion: cur, prev, words, cword and split as
# `_init_completion -s` sets them. Bash splits "--vehicle=C" at the "="
# (a COMP_WORDBREAKS character) into "--vehicle" "=" "C"; they are joined
# again, and an --option=value under the cursor is split into prev and cur.
_railwave_init()
{
    local i w join=false
    words=()
    cword=0
    for ((i = 0; i < ${#COMP_WORDS[@]}; i++)); do
        w=${COMP_WORDS[i]}
        if $join || [[ $w == = && ${#words[@]} -gt 0 && ${words[-1]} == --* &&
            ${words[-1]} != *=* ]]; then
            words[-1]+=$w
            join=false
            [[ $w == = ]] && join=true
        else
            words+=("$w")
        fi
        ((i == COMP_CWORD)) && cword=$((${#words[@]} - 1))
    done
    cur=${words[cword]-}
    prev=
    ((cword > 0)) && prev=${words[cword - 1]}
    split=false
    if [[ $cur == --*=* ]]; then
        prev=${cur%%=*} cur=${cur#*=} split=true
    fi
    return 0
}

_railwave()
{
    local cur prev words cword split=false
    COMPREPLY=()
    if declare -F _init_completion >/dev/null; then
        _init_completion -s || return
    else
        _railwave_init
    fi
    local prog=${words[0]}
    # shellcheck disable=SC2088 # a ~ typed as such, not expanded by bash
    [[ $prog == "~/"* ]] && prog=$HOME/${prog#"~/"}

    # the subcommand: the first word after the program that is no option
    local sub='' i
    for ((i = 1; i < cword; i++)); do
        if [[ ${words[i]} != -* ]]; then
            sub=${words[i]}
            break
        fi
    done
    local table line names=''
    if [[ -z $sub ]]; then
        if [[ $cur == -* ]]; then
            table=$(_railwave_options)
        else
            _railwave_words "$(_railwave_subcommands)"
            return 0
        fi
    else
        table=$(_railwave_options "$sub")

        # which option, if any, the word under the cursor is a value of:
        # walk the words after the subcommand, counting each option's values
        local opt='' nth=0 left=0 j w spec
        if $split; then
            spec=$(_railwave_option_of "$table" "$prev")
            [[ $spec ]] && ((${spec##* } > 0)) && opt=${spec%% *} nth=1
        else
            for ((j = i + 1; j < cword; j++)); do
                w=${words[j]}
                if ((left > 0)); then
                    left=$((left - 1)) nth=$((nth + 1))
                    continue
                fi
                opt='' nth=0
                [[ $w == --?* ]] || continue
                spec=$(_railwave_option_of "$table" "$w")
                [[ $spec ]] || continue
                opt=${spec%% *} left=${spec##* }
                [[ $w == *=* ]] && left=$((left - 1)) nth=1
            done
            if ((left > 0)); then
                nth=$((nth + 1))
            else
                opt=
            fi
        fi
        if [[ $opt ]]; then
            _railwave_values "$sub" "$opt" "$nth"
            # bash replaces only what follows the "=" when "=" breaks words
            if $split && [[ $COMP_WORDBREAKS != *=* ]]; then
                COMPREPLY=("${COMPREPLY[@]/#/$prev=}")
            fi
            return 0
        fi
        # merge takes the shards' files; the others no positional arguments:
        # options, even for an empty word
        if [[ $sub == merge && $cur != -* ]]; then
            _railwave_files '*.csv'
            return 0
        fi
        [[ -z $cur || $cur == -* ]] || return 0
    fi
    while read -r line; do
        [[ $line ]] && names+=" ${line%% *}"
    done <<<"$table"
    _railwave_words "$names"
    return 0
}
complete -F _railwave railwave
